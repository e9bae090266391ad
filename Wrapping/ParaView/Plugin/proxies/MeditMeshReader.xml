<ServerManagerConfiguration>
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
  </ProxyGroup>
</ServerManagerConfiguration>
