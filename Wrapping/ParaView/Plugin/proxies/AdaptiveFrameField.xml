<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AdaptiveFrameField" class="vtkMFAdaptiveFrameField"
                 label="Adaptive Frame Field"
                 base_proxygroup="internal_filters" base_proxyname="MetricMeshInput">
      <Documentation
        long_help="Frame field on an octree refined where resolution is needed."
        short_help="Frame field, singular graph and leaves of an adaptive octree.">
        The octree covers the cube around the mesh's bounding box (its leaves are cubes); Depth
        is its finest depth. Leaves are refined
        (and 2:1 balanced) by the chosen criteria: every leaf to Interior Depth, leaves meeting
        the boundary to Boundary Depth, leaves where the metric varies to Metric Depth, leaves near
        the singular curves of a first, coarser solve to Singular Depth (-1: off). Output 0: the
        leaves (voxels) with Frame, Rotation, SH, Energy, Constraint, Depth; output 1: the field
        resampled to a uniform grid over that cube, Mask marking the inside (for Frame Glyphs, Frame Streamlines and the .fra export);
        output 2: the singular graph. See docs/adaptive.md.
      </Documentation>
      <OutputPort name="Leaves" index="0" />
      <OutputPort name="Resampled" index="1" />
      <OutputPort name="Singular Graph" index="2" />
      <IntVectorProperty name="Depth" command="SetDepth" number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="0" max="12" />
        <Documentation>The finest depth: 2^(Depth+1) cells per axis at the finest leaves.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InteriorDepth" command="SetInteriorDepth" number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="-1" max="12" />
        <Documentation>Every leaf at least this deep.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryDepth" command="SetBoundaryDepth" number_of_elements="1"
                         default_values="-2">
        <IntRangeDomain name="range" min="-2" max="12" />
        <Documentation>Leaves meeting the boundary to this depth (-2: Depth, -1: off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoundaryBand" command="SetBoundaryBand" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Extra distance of the boundary criterion, in leaf sizes.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MetricDepth" command="SetMetricDepth" number_of_elements="1"
                         default_values="-1">
        <IntRangeDomain name="range" min="-1" max="12" />
        <Documentation>Leaves where |grad A| h / |A| exceeds Metric Threshold to this depth.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MetricThreshold" command="SetMetricThreshold"
                            number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>The metric criterion's threshold on |grad A| h / |A|.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HolonomyDepth" command="SetHolonomyDepth" number_of_elements="1"
                         default_values="-1">
        <IntRangeDomain name="range" min="-1" max="12" />
        <Documentation>
          Leaves where the loop holonomy around one of the cube's faces turns by more than
          Holonomy Threshold to this depth.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HolonomyThreshold" command="SetHolonomyThreshold"
                            number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="3.2" />
        <Documentation>The holonomy criterion's threshold, in radians.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SingularDepth" command="SetSingularDepth" number_of_elements="1"
                         default_values="-1">
        <IntRangeDomain name="range" min="-1" max="12" />
        <Documentation>
          Leaves near the singular curves of a first, coarser solve to this depth; the field is
          then solved again on the refined tree.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SingularBand" command="SetSingularBand" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Distance of the singular criterion, in leaf sizes.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumNormalBlend" command="SetMaximumNormalBlend"
                            number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="90" />
        <Documentation>
          Off the sharp features a boundary leaf is aligned with the area-weighted mean normal of
          the surface inside its cube where that is at most this many degrees from the normal of
          the triangle nearest to its centre, else with that triangle's normal (as Frame Field's
          voxels). 0: always the nearest triangle's; 90: always the mean.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ResampleDepth" command="SetResampleDepth" number_of_elements="1"
                         default_values="-1">
        <IntRangeDomain name="range" min="-1" max="10" />
        <Documentation>Depth of the resampled output (-1: min(Depth, 6)).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Scheme" command="SetScheme" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thesis" />
          <Entry value="1" text="Recovered" />
          <Entry value="2" text="Centroid" />
          <Entry value="3" text="Piecewise Constant" />
        </EnumerationDomain>
        <Documentation>How W is evaluated inside the tets (as Rotation Coefficients).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CellMetric" command="SetCellMetric" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean" />
          <Entry value="1" text="Edge Lengths" />
        </EnumerationDomain>
        <Documentation>Piecewise Constant without a cell array MetricSqrt: each tet's metric is
          the mean of its vertex values or the metric with their edge lengths (as Rotation
          Coefficients).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Epsilon" command="SetEpsilon" number_of_elements="1"
                            default_values="1e-6">
        <DoubleRangeDomain name="range" min="1e-300" max="1" />
        <Documentation>Transport subdivision tolerance.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="300">
        <IntRangeDomain name="range" min="1" max="1000000" />
        <Documentation>MBO steps per tree level, at most.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="IdentityTransportTolerance"
                            command="SetIdentityTransportTolerance" number_of_elements="1"
                            default_values="1e-14">
        <DoubleRangeDomain name="range" min="0" max="1e-6" />
        <Documentation>
          Transports within this of the identity are applied as the identity (about halves the
          MBO time on flat metrics; 0: only exact identities).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumMemory"
                            command="SetMaximumMemory"
                            number_of_elements="1"
                            panel_visibility="advanced"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="131072" />
        <Documentation>
          Refuse trees whose estimated memory (the leaves counted on the coarse levels, before the
          fine ones are allocated) exceeds this many MiB; 0 means three quarters of the machine's
          physical memory.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Refinement">
        <Property name="Depth" />
        <Property name="InteriorDepth" />
        <Property name="BoundaryDepth" />
        <Property name="BoundaryBand" />
        <Property name="MetricDepth" />
        <Property name="MetricThreshold" />
        <Property name="HolonomyDepth" />
        <Property name="HolonomyThreshold" />
        <Property name="SingularDepth" />
        <Property name="SingularBand" />
      </PropertyGroup>
      <PropertyGroup label="Boundary">
        <Property name="MaximumNormalBlend" />
      </PropertyGroup>
      <PropertyGroup label="Solve">
        <Property name="Scheme" />
        <Property name="CellMetric" />
        <Property name="Epsilon" />
        <Property name="MaximumIterations" />
        <Property name="IdentityTransportTolerance" />
        <Property name="ResampleDepth" />
        <Property name="MaximumMemory" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
