<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TetSingularities" class="vtkMFTetSingularities" label="Tet Singularities">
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
      <DoubleVectorProperty name="AlignmentThreshold"
                         command="SetAlignmentThreshold"
                         number_of_elements="1"
                         default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A curve whose quarter turns have a rotation axis at |mean cos| below this with its
          tangent is typed other (5) instead of valence 3 or 5; a raw edge, against its own axis,
          misaligned (4).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="JunctionCoreLength"
                         command="SetJunctionCoreLength"
                         number_of_elements="1"
                         default_values="2">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          A curve of type other between two junctions, at most this many mean mesh-edge lengths
          long, is the core of one junction resolved on the mesh as two vertices: it is
          contracted. 0 keeps it.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations"
                         command="SetSmoothingIterations"
                         number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          Taubin smoothing pairs for the curves' geometry (nodes fixed, every point within the
          mean length of the mesh edges at its vertex); 0 draws the raw chain of mesh edges.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputRawEdges"
                         command="SetOutputRawEdges"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the singular mesh edges (one line each, with their own loop's type) instead of
          the curves, for debugging.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Classification">
        <Property name="AlignmentThreshold" />
        <Property name="JunctionCoreLength" />
      </PropertyGroup>
      <PropertyGroup label="Geometry">
        <Property name="SmoothingIterations" />
        <Property name="OutputRawEdges" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
