<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
        <!-- attribute_type: the default is the active tensors (MetricSqrt, as Metric Field and
             Metric Design set it), not the alphabetically first 9-component array. -->
        <ArrayListDomain name="array_list" input_domain_name="input_array"
                         attribute_type="Tensors">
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
          <Entry value="2" text="Centroid" />
          <Entry value="3" text="Piecewise Constant" />
        </EnumerationDomain>
        <Documentation>
          Discretisation of W written to ConnectionW. Thesis: linear A, per-tet curl, W solved
          pointwise. Recovered (the default): the vertex-recovered W interpolated linearly
          (O(h^2) in every direction). Centroid (formerly "Constant Metric"): the thesis W at the
          tet centroid, constant per tet. Piecewise Constant: Fang et al.'s metric constant per
          tet (a cell array MetricSqrt, else the mean of the vertex values); W is zero inside
          the tets, the connection is a rotation at each face. See docs/discretisation.md.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Connection">
        <Property name="SelectInputArray" />
        <Property name="Scheme" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
