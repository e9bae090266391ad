<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TetSingularities" class="vtkMFTetSingularities" label="Tet Singularities"
                 base_proxygroup="internal_filters" base_proxyname="SingularGraphOptions">
      <Documentation
        long_help="The singular graph of a per-tet frame field on a tet mesh (a .mesh plus a .fra)."
        short_help="Singular graph of a per-tet frame field.">
        Composes the face matchings of the ring of tets around every interior mesh edge (given
        as the field array FaceMatchings, the rows of a .perm file, or recomputed from the frames
        as the nearest of the 24 rotations) and classifies the loop like Singularities does on a
        voxel grid; the singular edges form the same graph, with the same cells, cell arrays
        (CurveId, Valence, Type, Length, RawLength, Closed, NodeType, Degree) and field arrays,
        so that fields from any tool compare in one set of terms.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="frame" attribute_type="cell" number_of_components="9" />
        <Documentation>
          Tets with the cell array Frame (9, row-major F, columns = the tet's frame vectors, F =
          A^-1 R in a metric), and optionally the field array FaceMatchings (5 integers per row:
          tet a, tet b, p1 p2 p3 as in a .perm file).
        </Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
