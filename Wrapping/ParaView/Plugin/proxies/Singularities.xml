<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="Singularities" class="vtkMFSingularities" label="Singularities"
                 base_proxygroup="internal_filters" base_proxyname="SingularGraphOptions">
      <Documentation
        long_help="The singular graph of a voxel frame field: nodes and whole curves coloured by valence."
        short_help="Singular graph of a frame field.">
        Matches consecutive frames after transport around every interior grid edge and
        classifies the loop; the singular edges form a graph: a vertex per node (junctions,
        boundary ends, interior ends: NodeType, Degree) and one smoothed polyline per whole curve
        with one type (CurveId, Valence, Type, Length, RawLength, Closed). Field arrays:
        NumberOfCurves, Valence3Curves, Valence5Curves, HalfTurnCurves, OtherCurves, Junctions,
        BoundaryEnds, InteriorEnds, TotalLength, TotalRawLength, MaxHolonomyAngle,
        MaxResidualAngle, ...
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
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
