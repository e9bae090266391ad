<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FrameStreamlines" class="vtkMFFrameStreamlines" label="Frame Streamlines"
                 base_proxygroup="internal_filters" base_proxyname="FrameFieldInput">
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
      <PropertyGroup label="Seeds">
        <Property name="Direction" />
        <Property name="SeedStride" />
      </PropertyGroup>
      <PropertyGroup label="Integration">
        <Property name="StepLength" />
        <Property name="MaximumNumberOfSteps" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
