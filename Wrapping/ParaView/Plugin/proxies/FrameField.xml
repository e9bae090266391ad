<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FrameField" class="vtkMFFrameField" label="Frame Field"
                 base_proxygroup="internal_filters" base_proxyname="ThreadOptions">
      <Documentation
        long_help="Octahedral frame field in the metric on a voxel grid (MBO, Palmer, Bommes, Solomon 2020)."
        short_help="Frame field optimisation in the metric.">
        Optimises a frame field F = A^-1 R (columns g-orthonormal) on the voxel grid of
        Rotation Coefficients, or on a grid of Depth built internally from a tetrahedral mesh
        with MetricSqrt. Each iteration is one backward-Euler heat step of the connection
        Laplacian (neighbours transported by the rotation coefficients) followed by the
        projection onto the octahedral variety and, at the boundary, onto frames with one
        vector g-orthogonal to the boundary; coarse to fine over grid levels. Point arrays:
        Frame, Rotation, SH, Energy, Mask, Constraint, plus (Pass Coefficient Arrays) the
        coefficients passed through for Singularities. Field arrays: Iterations, EnergyHistory, FinalEnergy, ... Runs on all
        cores (or Thread Number threads), reports progress and can be aborted (the output is
        then the field so far).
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
          Grid depth d when Input is a mesh: cubic voxels, 2^(d+1) along the longest side of its
          bounding box; ignored for a coefficients image.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize"
                            command="SetVoxelSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Mesh input: Edge length of the cubic voxels; positive values override Depth (0: from
          Depth, the longest side of the bounding box over 2^(Depth+1)).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StretchedVoxels"
                         command="SetStretchedVoxels"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Mesh input: 2^(Depth+1) voxels along every axis, stretched to the box (the grids before
          cubic voxels; non-cubic voxels on a non-cubic box).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle"
                            command="SetFeatureAngle"
                            number_of_elements="1"
                            default_values="45">
        <DoubleRangeDomain name="range" min="1" max="89" />
        <Documentation>
          Sharp features of the boundary mesh: an edge whose faces' normals are at least this
          many degrees apart (and not folded beyond 135) is a convex or concave feature edge;
          the voxels it crosses get fully fixed frames (both faces' normals are frame axes).
          45: the dihedral angle rounded to the nearest multiple of 90 degrees. The second
          output shows the classified edges (FeatureKind 1 convex, 2 concave, 5 corner).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RoundingWidth"
                            command="SetRoundingWidth"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Roundings narrower than this (in the mesh's length unit) count as sharp: a boundary
          voxel whose surface within a box of this side turns by FeatureAngle or more gets the
          frame best aligned with all of that surface's normals, so a small fillet is meshed as
          the edge it rounds and forces no singular curve along it. 0 (default): off, every
          rounding is resolved.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryVoxels"
                         command="SetBoundaryVoxels"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Surface Crossing" />
          <Entry value="1" text="Masked Neighbour" />
        </EnumerationDomain>
        <Documentation>
          Mesh input: which voxels are boundary voxels (their frames are aligned with the
          surface): those the boundary surface crosses (the default), or those with a voxel
          outside the domain next to them (the rule before sharp features; for comparison).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumNormalBlend"
                            command="SetMaximumNormalBlend"
                            number_of_elements="1"
                            default_values="10">
        <DoubleRangeDomain name="range" min="0" max="90" />
        <Documentation>
          Mesh input: off the sharp features a boundary voxel is aligned with the area-weighted
          mean normal of the surface inside it where that is at most this many degrees from the
          normal of the triangle nearest to its centre, else with that triangle's normal (the mean
          of faces farther apart, a crease or vertex of a coarse surface, is normal to none of
          them). 0: always the nearest triangle's; 90: always the mean.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CoefficientScheme"
                         command="SetCoefficientScheme"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis" />
          <Entry value="1" text="Recovered" />
          <Entry value="2" text="Centroid" />
          <Entry value="3" text="Piecewise Constant" />
        </EnumerationDomain>
        <Documentation>
          Connection scheme of the rotation coefficients computed here when Input is a mesh
          (ignored for a coefficients image). Recovered (the default) interpolates a
          vertex-recovered W and gives smooth transports; the thesis scheme's per-tet constant
          curl makes the transports jump between tets. Centroid: the thesis W at the tet centroid
          (formerly "Constant Metric"); Piecewise Constant: a metric constant per tet, rotations
          at the faces (docs/discretisation.md).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CoefficientCellMetric"
                         command="SetCoefficientCellMetric"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean" />
          <Entry value="1" text="Edge Lengths" />
        </EnumerationDomain>
        <Documentation>
          Piecewise Constant without a cell array MetricSqrt: each tet's metric is the mean of
          its vertex values or the metric with their edge lengths (CellMetric of Rotation
          Coefficients).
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
      <DoubleVectorProperty name="IdentityTransportTolerance"
                         command="SetIdentityTransportTolerance"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e-06" />
        <Documentation>
          Transports whose quaternion's vector part is at most this long are applied as the
          identity (0: only exact identities; 1e-14 skips the round-off identities of the segment
          walk and about halves the optimisation time).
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
      <IntVectorProperty name="SinglePrecision"
                         command="SetSinglePrecision"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Store the optimiser's work vectors and rotations in single precision (computing in
          double) and make Frame, Rotation and SH float arrays: under 400 instead of about 540
          bytes per voxel at depth 6. Off: double throughout, the field to its last bits (same
          singular curves, energy within 0.1 % on the thesis experiments).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PassCoefficientArrays"
                         command="SetPassCoefficientArrays"
                         number_of_elements="1"
                         panel_visibility="advanced"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Pass the input's coefficient arrays (RotationXPlus/YPlus/ZPlus, PairValid, MetricSqrt)
          to the output, so that Singularities runs on this output alone. Off: the output holds
          the frame field only (a saved file does not repeat the coefficients image); give
          Singularities the coefficients on its Coefficients input instead.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Frames" index="0" />
      <OutputPort name="Feature Edges" index="1" />
      <PropertyGroup label="Coefficients (mesh input)">
        <Property name="Depth" />
        <Property name="VoxelSize" />
        <Property name="StretchedVoxels" />
        <Property name="CoefficientScheme" />
        <Property name="CoefficientCellMetric" />
      </PropertyGroup>
      <PropertyGroup label="Iterations">
        <Property name="MaximumIterations" />
        <Property name="RelativeTolerance" />
        <Property name="TauMultiplier" />
        <Property name="TauExponent" />
        <Property name="RefineTau" />
        <Property name="CGMaximumIterations" />
        <Property name="CGTolerance" />
        <Property name="IdentityTransportTolerance" />
      </PropertyGroup>
      <PropertyGroup label="Boundary">
        <Property name="FeatureAngle" />
        <Property name="RoundingWidth" />
        <Property name="BoundaryVoxels" />
        <Property name="MaximumNormalBlend" />
      </PropertyGroup>
      <PropertyGroup label="Coarse to Fine">
        <Property name="CoarseToFine" />
        <Property name="CoarsestSize" />
        <Property name="MaximumCoarseHolonomy" />
      </PropertyGroup>
      <PropertyGroup label="Initial Field">
        <Property name="InitialField" />
        <Property name="Seed" />
      </PropertyGroup>
      <PropertyGroup label="Memory">
        <Property name="MaximumMemory" />
        <Property name="SinglePrecision" />
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="PassCoefficientArrays" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
