<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- vtkMFTetrahedralize without an input connection meshes a box. -->
    <SourceProxy name="TetGenBox" class="vtkMFTetrahedralize" label="TetGen Box"
                 base_proxygroup="internal_sources" base_proxyname="TetGenMeshingOptions">
      <Documentation
        long_help="Quality tetrahedral mesh of an axis-aligned box (TetGen 1.5)."
        short_help="Tetrahedral mesh of a box.">
        Meshes the axis-aligned box given by Bounds with TetGen 1.5. The output is an
        unstructured grid of positively oriented tetrahedra with double-precision points.
        Max Volume and Radius Edge Ratio map to TetGen's "a" and "q" switches.
      </Documentation>
      <DoubleVectorProperty name="Bounds"
                            command="SetBounds"
                            number_of_elements="6"
                            default_values="0 1 0 1 0 1">
        <Documentation>
          The box to mesh as (xmin, xmax, ymin, ymax, zmin, zmax); min must be below max on
          every axis. Default: the unit cube.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Box">
        <Property name="Bounds" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
