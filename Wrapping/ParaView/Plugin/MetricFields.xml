<ServerManagerConfiguration>
  <!--
    Server-manager proxies for the MetricFields::Filters module. Every parameter of every filter
    is exposed with the default of the C++ class (keep them in sync with Filters/vtkMF*.h) and a
    range; ParaView's progress bar is driven by the filters' own UpdateProgress calls.
    Python names (paraview.simple) are the labels without spaces: MeditMeshReader, TetGenBox,
    TetGenSurface.
  -->
  <ProxyGroup name="sources">
    <!-- Readers are reached through File > Open (the ReaderFactory hint), not through the
         Sources menu: a menu entry would create a reader without a file name. -->
    <SourceProxy name="MeditMeshReader" class="vtkMFMeditReader" label="Medit Mesh Reader">
      <Documentation
        long_help="Reads the tetrahedra of a Medit .mesh file."
        short_help="Reads Medit .mesh tetrahedral meshes.">
        Reads the Vertices and Tetrahedra sections of an ASCII Medit .mesh file into an
        unstructured grid of tetrahedra with double-precision points, in file order. The cell
        array MeditReference holds the reference number the file gives each tetrahedron. Tet
        orientation is kept as in the file; the MetricFields filters accept both orientations.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The Medit .mesh file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="mesh"
                       file_description="Medit Mesh Files (MetricFields)" />
      </Hints>
    </SourceProxy>

    <!-- vtkMFTetrahedralize without an input connection meshes a box. -->
    <SourceProxy name="TetGenBox" class="vtkMFTetrahedralize" label="TetGen Box">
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
      <DoubleVectorProperty name="MaxVolume"
                            command="SetMaxVolume"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Upper bound on the volume of a tetrahedron (TetGen "a"). 0 means no bound. A bound
          that would create more than 5e7 tetrahedra is refused.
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
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- vtkMFTetrahedralize with a closed surface on port 0 meshes the enclosed volume. -->
    <SourceProxy name="TetGenSurface" class="vtkMFTetrahedralize" label="TetGen Surface">
      <Documentation
        long_help="Quality tetrahedral mesh of the volume enclosed by a closed triangle surface (TetGen 1.5)."
        short_help="Tetrahedral mesh inside a closed surface.">
        Meshes the volume enclosed by a closed, non-self-intersecting polygonal surface with
        TetGen 1.5; the polygons are used as facets. Apply Extract Surface first to mesh the
        boundary of a volume dataset. The output is an unstructured grid of positively oriented
        tetrahedra with double-precision points.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A closed triangle (or polygon) surface.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaxVolume"
                            command="SetMaxVolume"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Upper bound on the volume of a tetrahedron (TetGen "a"). 0 means no bound.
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
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
