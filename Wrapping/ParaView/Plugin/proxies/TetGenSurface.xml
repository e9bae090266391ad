<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- vtkMFTetrahedralize with a closed surface on port 0 meshes the enclosed volume. -->
    <SourceProxy name="TetGenSurface" class="vtkMFTetrahedralize" label="TetGen Surface"
                 base_proxygroup="internal_sources" base_proxyname="TetGenMeshingOptions">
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
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
