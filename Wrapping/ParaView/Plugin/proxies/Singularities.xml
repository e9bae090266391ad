<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
      <PropertyGroup label="Classification">
        <Property name="AlignmentThreshold" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
