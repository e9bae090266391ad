<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="Singularities" class="vtkMFSingularities" label="Singularities">
      <Documentation
        long_help="The singular graph of a frame field (voxel frames, or one frame per tet): nodes and whole curves coloured by valence."
        short_help="Singular graph of a frame field.">
        Matches consecutive frames after transport around every interior grid edge and
        classifies the loop; the singular edges form a graph: a vertex per node (junctions,
        boundary ends, interior ends: NodeType, Degree) and one smoothed polyline per whole curve
        with one type (CurveId, Valence, Type, Length, RawLength, Closed). Field arrays:
        NumberOfCurves, Valence3Curves, Valence5Curves, HalfTurnCurves, OtherCurves, Junctions,
        BoundaryEnds, InteriorEnds, TotalLength, TotalRawLength, MaxHolonomyAngle,
        MaxResidualAngle, ...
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
        <InputArrayDomain name="frames" attribute_type="any" number_of_components="9" />
        <Documentation>
          The output of Frame Field: the point array Rotation (9, row-major R), and optionally
          Mask, the transports RotationXPlus/YPlus/ZPlus and MetricSqrt (without the transports
          here or on Coefficients the grid is taken as flat, with a warning). Or tets with one frame each: the cell
          array Frame (9, row-major F, columns = frame vectors, F = A^-1 R in a metric), and
          optionally the field array FaceMatchings (5 integers per row: tet a, tet b, p1 p2 p3
          as in a .perm file; without it the matchings are recomputed from the frames).
        </Documentation>
      </InputProperty>
      <InputProperty name="Coefficients"
                     command="SetInputConnection"
                     port_index="1"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          Optional: the output of Rotation Coefficients (or a coefficients.vti written by
          metricfields) on the frames' voxel grid. The transports and MetricSqrt are then taken
          from it, for frames written without them (Frame Field's Pass Coefficient Arrays off).
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="AlignmentThreshold"
                         command="SetAlignmentThreshold"
                         number_of_elements="1"
                         default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A curve whose quarter turns have a rotation axis at |mean cos| below this with its
          tangent is typed other (5) instead of valence 3 or 5; a raw edge, against its own axis,
          misaligned (4).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="JunctionCoreLength"
                         command="SetJunctionCoreLength"
                         number_of_elements="1"
                         default_values="2">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          A curve of type other between two junctions, at most this many voxels (tets: mean
          mesh-edge lengths) long, is the core of one junction resolved as two corners: it is
          contracted. 0 keeps it.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations"
                         command="SetSmoothingIterations"
                         number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          Taubin smoothing pairs for the curves' geometry (nodes fixed, every point within the
          voxels around its corner, or within the mean length of the mesh edges at its vertex);
          0 draws the raw staircase or chain of mesh edges.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputRawEdges"
                         command="SetOutputRawEdges"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the singular edges (dual edges of the grid, or mesh edges; one line each, with
          their own loop's type) instead of the curves, for debugging.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Classification">
        <Property name="AlignmentThreshold" />
        <Property name="JunctionCoreLength" />
      </PropertyGroup>
      <PropertyGroup label="Geometry">
        <Property name="SmoothingIterations" />
        <Property name="OutputRawEdges" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
