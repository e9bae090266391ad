<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricCurvature" class="vtkMFMetricCurvature" label="Metric Curvature"
                 base_proxygroup="internal_filters" base_proxyname="MetricMeshInput">
      <Documentation
        long_help="The curvature map of a metric: the holonomy of small loops in every tet."
        short_help="Where a metric forces singular curves.">
        Adds the cell arrays Curvature (radians per unit area; colour by it) and CurvatureTensor
        (column k: the rotation of a frame carried around a small loop in the plane normal to
        e_k, per unit area) and the field array IntegratedCurvature. A flat metric has none;
        where the curvature is large the frame field must twist or place singular curves, so
        this shows before optimising where the metric will force them.
      </Documentation>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
