<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricCurvature" class="vtkMFMetricCurvature" label="Metric Curvature"
                 base_proxygroup="internal_filters" base_proxyname="ThreadOptions">
      <Documentation
        long_help="The curvature map of a metric: the holonomy of small loops in every tet."
        short_help="Where a metric forces singular curves.">
        Adds the cell arrays Curvature (radians per unit area; colour by it) and CurvatureTensor
        (column k: the rotation of a frame carried around a small loop in the plane normal to
        e_k, per unit area) and the field array IntegratedCurvature. A flat metric has none;
        where the curvature is large the frame field must twist or place singular curves, so
        this shows before optimising where the metric will force them.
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
          Metric Field or Metric Design.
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
        <Documentation>The 9-component point array holding A (normally MetricSqrt).</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Metric">
        <Property name="SelectInputArray" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
