<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RotationCoefficients" class="vtkMFRotationCoefficients"
                 label="Rotation Coefficients"
                 base_proxygroup="internal_filters" base_proxyname="ThreadOptions">
      <Documentation
        long_help="Parallel transport of frames between neighbouring voxels of a grid over the mesh."
        short_help="Rotation coefficients between voxels.">
        Builds a voxel grid over the mesh (its bounding box, or Bounds) whose points are the
        voxel centres, and computes for every voxel the rotation R_qp to its +x, +y and +z
        neighbours (point arrays RotationXPlus, RotationYPlus, RotationZPlus: unit quaternions
        w, x, y, z), so that parallel frames satisfy R(p) = R_qp R(q). Each transport walks the
        segment exactly through the tets and integrates the connection with recursive midpoint
        subdivision to tolerance Epsilon. PairValid marks pairs whose segment lies in the
        domain, Mask the voxel centres inside it, MetricSqrt the metric at the centres. Runs on
        all cores (or Thread Number threads; ParaView's own threading settings are not changed)
        and can be aborted.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="9" />
        <Documentation>
          A tetrahedral mesh with a 9-component point array A = g^(1/2), such as the output of
          Metric Field.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            label="Metric Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <!-- attribute_type: the default is the active tensors (MetricSqrt, as Metric Field and
             Metric Design set it), not the alphabetically first 9-component array. -->
        <ArrayListDomain name="array_list" input_domain_name="input_array"
                         attribute_type="Tensors">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The 9-component point array holding A = g^(1/2), row-major (normally MetricSqrt).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Depth"
                         command="SetDepth"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Grid depth d: cubic voxels, 2^(d+1) along the longest side of the box (0: split once;
          4: 32^3 voxels on a cube); the other axes get the voxels they need, padded for the
          coarse-to-fine levels. Used unless VoxelSize or all three Dimensions are positive.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize"
                            command="SetVoxelSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Edge length of the cubic voxels; positive values override Depth (0: from
          Depth, the longest side of the bounding box over 2^(Depth+1)).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StretchedVoxels"
                         command="SetStretchedVoxels"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          2^(Depth+1) voxels along every axis, stretched to the box (the grids before
          cubic voxels; non-cubic voxels on a non-cubic box).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="0 0 0">
        <IntRangeDomain name="range" min="0 0 0" max="256 256 256" />
        <Documentation>
          Explicit voxel counts per axis, stretched to the box, used instead of Depth when all
          three are positive.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseCustomBounds"
                         command="SetUseCustomBounds"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Grid the box given by Bounds instead of the mesh's bounding box.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Bounds"
                            command="SetBounds"
                            number_of_elements="6"
                            default_values="0 1 0 1 0 1">
        <Documentation>
          The voxel box (xmin, xmax, ymin, ymax, zmin, zmax) when Use Custom Bounds is on.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomBounds" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Epsilon"
                            command="SetEpsilon"
                            number_of_elements="1"
                            default_values="1e-06">
        <DoubleRangeDomain name="range" min="1e-12" max="0.01" />
        <Documentation>
          Subdivision tolerance of the transport (1/length^2): a step a -> b is accepted when
          ||R_ab - R_mb R_am||_F^2 &lt; Epsilon |b - a|^2; the error is about 0.1 sqrt(Epsilon)
          per unit length. Must be positive.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSubdivisionDepth"
                         command="SetMaximumSubdivisionDepth"
                         panel_visibility="advanced"
                         number_of_elements="1"
                         default_values="16">
        <IntRangeDomain name="range" min="1" max="40" />
        <Documentation>
          Cap on the subdivision depth of one straight piece (2^cap sub-steps); hits are
          counted in the field array SubdivisionCapHits and reported as a warning.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis" />
          <Entry value="1" text="Recovered" />
          <Entry value="2" text="Centroid" />
          <Entry value="3" text="Piecewise Constant" />
        </EnumerationDomain>
        <Documentation>
          Discretisation of the connection W along the segments. Thesis: linear A, per-tet
          curl. Recovered: vertex-recovered W interpolated linearly (O(h^2) in every
          direction). Centroid (formerly "Constant Metric"): the thesis W at the tet centroid.
          Piecewise Constant: Fang et al.'s metric constant per tet (a cell array MetricSqrt,
          else the mean of the vertex values), a rotation at each crossed face. See
          docs/discretisation.md.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CellMetric"
                         command="SetCellMetric"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean" />
          <Entry value="1" text="Edge Lengths" />
        </EnumerationDomain>
        <Documentation>
          Piecewise Constant without a cell array MetricSqrt: each tet's metric is the mean of
          its vertex values, or the metric with the vertex metric's six edge lengths (neighbours
          then agree on their shared faces; first order under refinement, where the mean does not
          converge). Ignored by the other schemes; Edge Lengths together with a cell array
          MetricSqrt is an error.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfVoxels"
                         command="SetMaximumNumberOfVoxels"
                         panel_visibility="advanced"
                         number_of_elements="1"
                         default_values="16777216">
        <IntRangeDomain name="range" min="1" max="134217728" />
        <Documentation>
          Grids with more voxels are refused before anything is allocated (the output needs
          about 170 bytes per voxel; the default 256^3 is about 2.9 GB).
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Grid">
        <Property name="Depth" />
        <Property name="VoxelSize" />
        <Property name="StretchedVoxels" />
        <Property name="Dimensions" />
        <Property name="UseCustomBounds" />
        <Property name="Bounds" />
        <Property name="MaximumNumberOfVoxels" />
      </PropertyGroup>
      <PropertyGroup label="Transport">
        <Property name="SelectInputArray" />
        <Property name="Scheme" />
        <Property name="CellMetric" />
        <Property name="Epsilon" />
        <Property name="MaximumSubdivisionDepth" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
