<ServerManagerConfiguration>
  <!--
    Property sets that several proxies share. A proxy takes one with
    base_proxygroup / base_proxyname: ParaView copies the base's properties and property
    groups into it (vtkSIProxyDefinitionManager::MergeProxyDefinition), so each is written once.
    These proxies are never created themselves (no class, no menu entry).
  -->
  <ProxyGroup name="internal_sources">
    <!-- TetGen Box and TetGen Surface (vtkMFTetrahedralize). -->
    <SourceProxy name="TetGenMeshingOptions">
      <Documentation>TetGen's quality switches, shared by TetGen Box and TetGen Surface.</Documentation>
      <DoubleVectorProperty name="MaxVolume"
                            command="SetMaxVolume"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Upper bound on the volume of a tetrahedron (TetGen "a"). 0 means no bound. For a box,
          a bound that would create more than 5e7 tetrahedra is refused.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio"
                            command="SetRadiusEdgeRatio"
                            number_of_elements="1"
                            default_values="1.4">
        <DoubleRangeDomain name="range" min="0" max="4" />
        <Documentation>
          Bound on the radius-edge ratio of the tetrahedra (TetGen "q"). 0 disables quality
          refinement; otherwise it must be at least 1.1, below which TetGen may not terminate
          (such values are refused).
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Meshing (TetGen)">
        <Property name="MaxVolume" />
        <Property name="RadiusEdgeRatio" />
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="internal_filters">
    <!-- The threading policy of every threaded filter (Filters/vtkMFThreads.h), as TTK's
         filters show it: Use All Cores, and Thread Number only when that is off. -->
    <SourceProxy name="ThreadOptions">
      <Documentation>The thread properties of the threaded MetricFields filters.</Documentation>
      <IntVectorProperty name="UseAllCores"
                         label="Use All Cores"
                         command="SetUseAllCores"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Use every core the application's SMP backend offers; the results do not depend on the
          thread count. Off: Thread Number threads. ParaView's own threading settings are not
          changed.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ThreadNumber"
                         label="Thread Number"
                         command="SetThreadNumber"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>
          The number of threads when Use All Cores is off (1 to 1024; 1 runs on the calling
          thread).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseAllCores" value="0" />
        </Hints>
      </IntVectorProperty>
      <PropertyGroup label="Threads">
        <Property name="UseAllCores" />
        <Property name="ThreadNumber" />
      </PropertyGroup>
    </SourceProxy>

    <!-- The frames input of Frame Glyphs and Frame Streamlines (vtkMFFrameGridSampling.h). -->
    <SourceProxy name="FrameFieldInput">
      <Documentation>The frames image and its frame array.</Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="any-except-field"
                          number_of_components="9" />
        <Documentation>
          A voxel grid whose points or cells carry a 9-component frame array (row-major F,
          normally Frame, as Frame Field writes it) and optionally the array Mask (no frame
          where it is 0).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            label="Frame Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The 9-component point or cell array holding F, row-major.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Frames">
        <Property name="SelectInputArray" />
      </PropertyGroup>
    </SourceProxy>

    <!-- The tet-mesh input with its metric array of the threaded filters that read a metric mesh
         (Metric Curvature, Adaptive Frame Field); inherits the thread properties. -->
    <SourceProxy name="MetricMeshInput"
                 base_proxygroup="internal_filters" base_proxyname="ThreadOptions">
      <Documentation>The metric mesh input and its metric array.</Documentation>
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
        <!-- attribute_type: the default is the active tensors (MetricSqrt, as Metric Field and
             Metric Design set it), not the alphabetically first 9-component array. -->
        <ArrayListDomain name="array_list" input_domain_name="input_array"
                         attribute_type="Tensors">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The 9-component point array holding A (normally MetricSqrt).</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Metric">
        <Property name="SelectInputArray" />
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
