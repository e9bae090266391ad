<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
      <PropertyGroup label="Metric Source">
        <Property name="Source" />
        <Property name="Preset" />
        <Property name="K" />
        <Property name="ConstantMatrix" />
        <Property name="SelectInputArray" />
        <Property name="IsMetric" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
