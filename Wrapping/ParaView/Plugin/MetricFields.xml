<ServerManagerConfiguration>
  <!--
    Server-manager proxies for the MetricFields::Filters module. Every parameter of every filter
    is exposed with the default of the C++ class (keep them in sync with Filters/vtkMF*.h) and a
    range; ParaView's progress bar is driven by the filters' own UpdateProgress calls.
    Python names (paraview.simple) are the labels without spaces: MeditMeshReader, TetGenBox,
    TetGenSurface, MetricField, MetricConnection, FrameGlyphs, FrameStreamlines; so are the
    property names (MetricField.InputArray, MetricConnection.MetricArray, ...).
  -->
  <ProxyGroup name="sources">
    <!-- Readers are reached through File > Open (the ReaderFactory hint), not through the
         Sources menu: a menu entry would create a reader without a file name. -->
    <SourceProxy name="MeditMeshReader" class="vtkMFMeditReader" label="Medit Mesh Reader">
      <Documentation
        long_help="Reads the tetrahedra of a Medit .mesh file."
        short_help="Reads Medit .mesh tetrahedral meshes.">
        Reads the Vertices and Tetrahedra sections of an ASCII Medit .mesh file into an
        unstructured grid of tetrahedra with double-precision points, in file order. The cell
        array MeditReference holds the reference number the file gives each tetrahedron. Tet
        orientation is kept as in the file; the MetricFields filters accept both orientations.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The Medit .mesh file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="mesh"
                       file_description="Medit Mesh Files (MetricFields)" />
      </Hints>
    </SourceProxy>

    <!-- vtkMFTetrahedralize without an input connection meshes a box. -->
    <SourceProxy name="TetGenBox" class="vtkMFTetrahedralize" label="TetGen Box">
      <Documentation
        long_help="Quality tetrahedral mesh of an axis-aligned box (TetGen 1.5)."
        short_help="Tetrahedral mesh of a box.">
        Meshes the axis-aligned box given by Bounds with TetGen 1.5. The output is an
        unstructured grid of positively oriented tetrahedra with double-precision points.
        Max Volume and Radius Edge Ratio map to TetGen's "a" and "q" switches.
      </Documentation>
      <DoubleVectorProperty name="Bounds"
                            command="SetBounds"
                            number_of_elements="6"
                            default_values="0 1 0 1 0 1">
        <Documentation>
          The box to mesh as (xmin, xmax, ymin, ymax, zmin, zmax); min must be below max on
          every axis. Default: the unit cube.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxVolume"
                            command="SetMaxVolume"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Upper bound on the volume of a tetrahedron (TetGen "a"). 0 means no bound. A bound
          that would create more than 5e7 tetrahedra is refused.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio"
                            command="SetRadiusEdgeRatio"
                            number_of_elements="1"
                            default_values="1.4">
        <DoubleRangeDomain name="range" min="0" max="4" />
        <Documentation>
          Bound on the radius-edge ratio of the tetrahedra (TetGen "q"). 0 disables quality
          refinement; otherwise it must be at least 1.1, below which TetGen may not terminate
          (such values are refused).
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- vtkMFTetrahedralize with a closed surface on port 0 meshes the enclosed volume. -->
    <SourceProxy name="TetGenSurface" class="vtkMFTetrahedralize" label="TetGen Surface">
      <Documentation
        long_help="Quality tetrahedral mesh of the volume enclosed by a closed triangle surface (TetGen 1.5)."
        short_help="Tetrahedral mesh inside a closed surface.">
        Meshes the volume enclosed by a closed, non-self-intersecting polygonal surface with
        TetGen 1.5; the polygons are used as facets. Apply Extract Surface first to mesh the
        boundary of a volume dataset. The output is an unstructured grid of positively oriented
        tetrahedra with double-precision points.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A closed triangle (or polygon) surface.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaxVolume"
                            command="SetMaxVolume"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Upper bound on the volume of a tetrahedron (TetGen "a"). 0 means no bound.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio"
                            command="SetRadiusEdgeRatio"
                            number_of_elements="1"
                            default_values="1.4">
        <DoubleRangeDomain name="range" min="0" max="4" />
        <Documentation>
          Bound on the radius-edge ratio of the tetrahedra (TetGen "q"). 0 disables quality
          refinement; otherwise it must be at least 1.1, below which TetGen may not terminate
          (such values are refused).
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MetricField" class="vtkMFMetricField" label="Metric Field">
      <Documentation
        long_help="Assigns the metric square root A = g^(1/2) to every point of a tetrahedral mesh."
        short_help="Metric square root per point.">
        Adds the point array MetricSqrt (9 components, row-major A = g^(1/2), symmetric positive
        definite) to a tetrahedral mesh. A comes from one of the thesis's presets (coordinates
        normalised to the mesh's bounding box, so the unit cube gives the thesis values), a
        constant matrix, a point array of 6 (XX, YY, ZZ, XY, YZ, XZ) or 9 (row-major) components,
        or a scalar size field h (A = I / h). Non-finite, non-symmetric or non-positive-definite
        input is rejected with an error naming the first bad point.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <!-- Only the Array and Size Field sources read an array, so the domain is optional: the
             filter stays available on meshes without point arrays. -->
        <InputArrayDomain name="input_array"
                          attribute_type="point"
                          number_of_components="1,6,9"
                          optional="1" />
        <Documentation>A mesh of tetrahedra (either orientation).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Source"
                         command="SetSource"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Preset" />
          <Entry value="1" text="Constant" />
          <Entry value="2" text="Array" />
          <Entry value="3" text="Size Field" />
        </EnumerationDomain>
        <Documentation>
          Where A comes from: a preset of the thesis, the constant matrix, a point array holding
          A (or g, with Is Metric) or a scalar size field h giving A = I / h.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Preset"
                         command="SetPreset"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Constant (A = I)" />
          <Entry value="1" text="Layers 2D" />
          <Entry value="2" text="Layers Isotropic" />
          <Entry value="3" text="Radial" />
        </EnumerationDomain>
        <Documentation>
          The thesis experiment used by the Preset source. Layers 2D: A = I below z = 1/3,
          diag(h, 1, h) with h = 3z(k-1) - k + 2 up to z = 2/3, diag(k, 1, k) above. Layers
          Isotropic: the same with h I. Radial: with r the infinity-norm distance to the box
          centre, A = I for r &lt; 1/6, rising linearly to k I at r = 1/3, k I beyond.
          Coordinates are normalised to the input's bounding box.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Source" value="0" />
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="K"
                            command="SetK"
                            number_of_elements="1"
                            default_values="10">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>
          Layer contrast k of the presets: A goes from I to k I (or to diag(k, 1, k)). Must be
          positive.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Source" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <!-- argument_is_array: SetConstantMatrix takes a double[9], not 9 arguments. -->
      <DoubleVectorProperty name="ConstantMatrix"
                            command="SetConstantMatrix"
                            argument_is_array="1"
                            number_of_elements="9"
                            default_values="1 0 0 0 1 0 0 0 1">
        <Documentation>
          The matrix of the Constant source, row-major (A, or g with Is Metric). Default: the
          identity. Must be symmetric positive definite.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Source" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="IsMetric"
                         command="SetIsMetric"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          When on, the constant matrix or the array holds the metric g itself and its square
          root is taken by eigen-decomposition; when off (default) it holds A = g^(1/2).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SelectInputArray"
                            label="Input Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array read by the Array source (6 or 9 components) or the Size Field
          source (1 component, h &gt; 0).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Source" value="2" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Source" value="3" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="MetricConnection" class="vtkMFConnection" label="Metric Connection">
      <Documentation
        long_help="The connection W of a metric field on a tetrahedral mesh."
        short_help="Connection W of the metric.">
        Computes the connection W of the metric (R dR^T = [W^T dx]_x) from the point array
        A = g^(1/2). Adds the cell arrays CurlMetricSqrt (the constant curl of the linear A in
        each tet) and ConnectionW (W at the tet centroid under the chosen scheme), the point
        array ConnectionWRecovered (W solved at each vertex from the volume-weighted average
        of the surrounding tet curls) and the field array ConnectionScheme. All are 9
        components, row-major.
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
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The 9-component point array holding A = g^(1/2), row-major (normally MetricSqrt; like
          every array selection it is picked from the input's arrays when the filter is created,
          so update the upstream first or set it explicitly in scripts).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis" />
          <Entry value="1" text="Recovered" />
          <Entry value="2" text="Constant Metric" />
        </EnumerationDomain>
        <Documentation>
          Discretisation of W written to ConnectionW. Thesis: linear A, per-tet curl, W solved
          pointwise. Recovered (the default): the vertex-recovered W interpolated linearly
          (O(h^2) in every direction). Constant Metric: Fang et al.'s per-tet constant metric.
          Thesis and Constant Metric agree at the centroid.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="RotationCoefficients" class="vtkMFRotationCoefficients"
                 label="Rotation Coefficients">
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
        all cores (vtkSMPTools, STDThread backend) and can be aborted.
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
        <ArrayListDomain name="array_list" input_domain_name="input_array">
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
          Grid depth d: 2^(d+1) voxels per axis (0: the box split once; 4: 32^3 voxels). Used
          unless all three Dimensions are positive.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="0 0 0">
        <IntRangeDomain name="range" min="0 0 0" max="256 256 256" />
        <Documentation>
          Explicit voxel counts per axis, used instead of Depth when all three are positive.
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
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis" />
          <Entry value="1" text="Recovered" />
          <Entry value="2" text="Constant Metric" />
        </EnumerationDomain>
        <Documentation>
          Discretisation of the connection W along the segments. Thesis: linear A, per-tet
          curl. Recovered: vertex-recovered W interpolated linearly (O(h^2) in every
          direction). Constant Metric: Fang et al.'s per-tet constant metric.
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
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="FrameField" class="vtkMFFrameField" label="Frame Field">
      <Documentation
        long_help="Octahedral frame field in the metric on a voxel grid (MBO, Palmer, Bommes, Solomon 2020)."
        short_help="Frame field optimisation in the metric.">
        Optimises a frame field F = A^-1 R (columns g-orthonormal) on the voxel grid of
        Rotation Coefficients, or on a grid of Depth built internally from a tetrahedral mesh
        with MetricSqrt. Each iteration is one backward-Euler heat step of the connection
        Laplacian (neighbours transported by the rotation coefficients) followed by the
        projection onto the octahedral variety and, at the boundary, onto frames with one
        vector g-orthogonal to the boundary; coarse to fine over grid levels. Point arrays:
        Frame, Rotation, SH, Energy, Mask, Constraint, plus the coefficients passed through for
        Singularities. Field arrays: Iterations, EnergyHistory, FinalEnergy, ... Runs on all
        cores, reports progress and can be aborted (the output is then the field so far).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <!-- Coefficients images carry the 4-component quaternions, meshes the 9-component
             MetricSqrt; the arrays are read by name. -->
        <InputArrayDomain name="coefficients"
                          data_type="vtkImageData"
                          attribute_type="point"
                          number_of_components="4" />
        <InputArrayDomain name="metric"
                          data_type="vtkUnstructuredGrid"
                          attribute_type="point"
                          number_of_components="9" />
        <Documentation>
          The output of Rotation Coefficients (RotationXPlus, RotationYPlus, RotationZPlus,
          Mask, MetricSqrt), or a tetrahedral mesh with the point array MetricSqrt.
        </Documentation>
      </InputProperty>
      <InputProperty name="BoundaryMesh"
                     command="SetInputConnection"
                     port_index="1"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          Optional: the tetrahedral mesh whose boundary faces give the boundary normals when
          Input is a coefficients image. Without it the normals are the axis directions of the
          missing neighbours (exact for a box, a staircase on curved domains).
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Depth"
                         command="SetDepth"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Grid depth d (2^(d+1) voxels per axis) when Input is a mesh; ignored for a coefficients
          image.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CoefficientScheme"
                         command="SetCoefficientScheme"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis" />
          <Entry value="1" text="Recovered" />
          <Entry value="2" text="Constant Metric" />
        </EnumerationDomain>
        <Documentation>
          Connection scheme of the rotation coefficients computed here when Input is a mesh
          (ignored for a coefficients image). Recovered (the default) interpolates a
          vertex-recovered W and gives smooth transports; the thesis scheme's per-tet constant
          curl makes the transports jump between tets.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumIterations"
                         command="SetMaximumIterations"
                         number_of_elements="1"
                         default_values="300">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>
          Diffusion steps (MBO iterations) per grid level, at most (1 to 1e6).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TauMultiplier"
                         command="SetTauMultiplier"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="50">
        <DoubleRangeDomain name="range" min="0.1" max="500" />
        <Documentation>
          Step schedule of the coarsest level: tau_s = Tau Multiplier / (lambda_1 s^Tau Exponent)
          (Palmer et al.'s modified MBO: 50 and 3). Positive.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TauExponent"
                         command="SetTauExponent"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="3">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Exponent of the step schedule (coarsest level and finer levels); 0 to 100.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RefineTau"
                         command="SetRefineTau"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="4">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>
          Step schedule of the finer levels: Refine Tau / s^Tau Exponent in grid units. Positive.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelativeTolerance"
                         command="SetRelativeTolerance"
                         number_of_elements="1"
                         default_values="0.0001">
        <DoubleRangeDomain name="range" min="0" max="0.01" />
        <Documentation>
          Early stop of a level when the relative energy change or the relative field change of an
          iteration is below this (0 to 1).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CGMaximumIterations"
                         command="SetCGMaximumIterations"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="20">
        <IntRangeDomain name="range" min="1" max="200" />
        <Documentation>
          Iteration cap of the conjugate-gradient solve of each heat step (1 to 100000).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CGTolerance"
                         command="SetCGTolerance"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Residual reduction of the conjugate-gradient solve of each heat step (0 to 1).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CoarseToFine"
                         command="SetCoarseToFine"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Solve coarse to fine: coarsen by 2 while every dimension is even and at least twice
          Coarsest Size and the coarse loop holonomy is at most Maximum Coarse Holonomy.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CoarsestSize"
                         command="SetCoarsestSize"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="8">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          Smallest grid dimension of a coarse level (coarse to fine).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumCoarseHolonomy"
                         command="SetMaximumCoarseHolonomy"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="3.14159265358979323846">
        <DoubleRangeDomain name="range" min="0" max="3.14159265358979323846" />
        <Documentation>
          Largest loop holonomy (radians) a coarse level may have; pi means no limit.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InitialField"
                         command="SetInitialField"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Identity" />
          <Entry value="1" text="Random" />
        </EnumerationDomain>
        <Documentation>
          Starting field of the coarsest level: R = I projected onto the boundary constraints
          (deterministic), or uniformly random rotations from Seed.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed"
                         command="SetSeed"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" max="1000000" />
        <Documentation>
          Random seed of the Random initial field.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumMemory"
                         command="SetMaximumMemory"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="0">
        <DoubleRangeDomain name="range" min="0" max="131072" />
        <Documentation>
          Refuse grids whose estimated memory exceeds this many MiB; 0 means three quarters of the
          machine's physical memory.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseAllCores"
                         label="Use All Cores"
                         command="SetUseAllCores"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Use every core the application's SMP backend offers (the frames do not depend on the
          thread count). Off: Thread Number threads.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ThreadNumber"
                         label="Thread Number"
                         command="SetThreadNumber"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>
          The number of threads when Use All Cores is off (1 to 1024; 1 runs on the calling
          thread).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseAllCores" value="0" />
        </Hints>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="Singularities" class="vtkMFSingularities" label="Singularities">
      <Documentation
        long_help="Singular curves of a voxel frame field, as polylines coloured by valence."
        short_help="Singular curves of a frame field.">
        Matches consecutive frames after transport around every interior grid edge and
        classifies the loop (valence 3 or 5 edge singularities, half turns, misaligned and other
        loops); singular edges are chained into polylines on the voxel-corner lattice. Cell
        arrays: Valence, Type, Length, Closed; field arrays: NumberOfCurves, Valence3Curves,
        Valence5Curves, TotalLength, MaxHolonomyAngle, MaxResidualAngle, ...
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="rotation" attribute_type="point" number_of_components="9" />
        <Documentation>
          The output of Frame Field: the point array Rotation (9, row-major R), and optionally
          Mask, the transports RotationXPlus/YPlus/ZPlus and MetricSqrt (without the transports
          the grid is taken as flat, with a warning).
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="AlignmentThreshold"
                         command="SetAlignmentThreshold"
                         number_of_elements="1"
                         default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A quarter-turn loop whose rotation axis makes |cos| below this with the edge is classified
          misaligned (Type 4) instead of valence 3 or 5.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="FrameGlyphs" class="vtkMFFrameGlyphs" label="Frame Glyphs">
      <Documentation
        long_help="Small boxes showing the frames F of a frame field on a subsampled voxel grid."
        short_help="Boxes showing the frames.">
        Draws one parallelepiped per sampled voxel with edges along the frame vectors (the
        columns of F), scaled so that the longest frame vector of the field spans Scale Factor
        of the sample distance; relative sizes (the metric's hex sizes) stay visible. Voxels
        with Mask == 0 get no glyph. The cell array FrameAxis (0, 1, 2) names the frame vector
        normal to each face, for colouring.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="any-except-field"
                          number_of_components="9" />
        <Documentation>
          A voxel grid whose points or cells carry a 9-component frame array (row-major F,
          normally Frame) and optionally the unsigned char array Mask.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            label="Frame Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The 9-component point or cell array holding F, row-major.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Stride"
                         command="SetStride"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>Glyph every Stride-th voxel along each axis (1 to 1024).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScaleFactor"
                            command="SetScaleFactor"
                            number_of_elements="1"
                            default_values="0.6">
        <DoubleRangeDomain name="range" min="0.01" max="2" />
        <Documentation>
          Size of the largest glyph relative to the sample distance (Stride times the smallest
          voxel spacing); 1e-6 to 100.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="FrameStreamlines" class="vtkMFFrameStreamlines" label="Frame Streamlines">
      <Documentation
        long_help="Streamlines of one direction of a frame field, with the octahedral ambiguity resolved locally."
        short_help="Streamlines of a frame direction.">
        Traces polylines that follow, at every step, the frame vector (of the six candidates
        +-F_i / |F_i|) best aligned with the current direction, interpolated trilinearly after
        matching each surrounding voxel's candidate to that direction. Seeds start along frame
        vector Direction of their voxel; integration is second-order Runge-Kutta, forward and
        backward, and stops on leaving the valid (Mask != 0) voxels, after Maximum Number Of
        Steps, or at a sharp turn (a singular curve). Cell arrays: SeedId and Length.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="any-except-field"
                          number_of_components="9" />
        <Documentation>
          A voxel grid with a 9-component frame array (normally Frame) and optionally Mask.
        </Documentation>
      </InputProperty>
      <InputProperty name="Seeds"
                     command="SetInputConnection"
                     port_index="1"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>
          Optional seed points (the points of any dataset). Without seeds, every Seed Stride-th
          valid voxel along each axis seeds a line.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            label="Frame Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The 9-component point or cell array holding F, row-major.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Direction"
                         command="SetDirection"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Vector 0" />
          <Entry value="1" text="Vector 1" />
          <Entry value="2" text="Vector 2" />
        </EnumerationDomain>
        <Documentation>Which frame vector (column of F) the seeds start along.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepLength"
                            command="SetStepLength"
                            number_of_elements="1"
                            default_values="0.25">
        <DoubleRangeDomain name="range" min="0.001" max="1" />
        <Documentation>
          Integration step as a fraction of the smallest voxel spacing (0.001 to 10).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps"
                         command="SetMaximumNumberOfSteps"
                         number_of_elements="1"
                         default_values="1000">
        <IntRangeDomain name="range" min="1" max="10000" />
        <Documentation>
          Maximum number of steps in each direction from a seed (1 to 1e6).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SeedStride"
                         command="SetSeedStride"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>
          Without seeds: seed every Seed Stride-th valid voxel along each axis (1 to 1024).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
