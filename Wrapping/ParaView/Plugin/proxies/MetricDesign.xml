<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricDesign" class="vtkMFMetricDesign" label="Metric Design">
      <Documentation
        long_help="Designs the metric A = g^(1/2) at every point of a tetrahedral mesh from a few constraints."
        short_help="Metric from a few constraints.">
        Adds the point arrays MetricSqrt (9 components, row-major, SPD) and Constrained to a
        tetrahedral mesh. The metric is interpolated in the log-Euclidean sense (log g solved on
        the mesh with the constraints as Dirichlet data, then exp), so it is SPD everywhere.
        Constraints: a boundary size, an interior size far from the constraints, and points (the
        second input, e.g. points placed with ParaView's sources or a selection) carrying a size
        (with optional StretchDirection and StretchRatio arrays), A, or g. Each point is snapped
        to the nearest vertex of the tet containing it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>A mesh of tetrahedra (either orientation).</Documentation>
      </InputProperty>
      <InputProperty name="Constraints"
                     command="SetInputConnection"
                     port_index="1"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="constraint_array"
                          attribute_type="point"
                          number_of_components="1,6,9"
                          optional="1" />
        <Documentation>
          Optional: points with a point array holding the constraint (see Constraint Type).
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <StringVectorProperty name="SelectConstraintArray"
                            label="Constraint Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values="0;1;0;0;Size"
                            default_values_delimiter=";"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="constraint_array">
          <RequiredProperties>
            <Property name="Constraints" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array of the constraint points (default Size).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ConstraintType"
                         command="SetConstraintType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Size" />
          <Entry value="1" text="Metric Square Root A" />
          <Entry value="2" text="Metric g" />
        </EnumerationDomain>
        <Documentation>
          How the constraint array is read: a target edge length h (1 component; A = I / h),
          A itself (9, row-major) or g (6: XX YY ZZ XY YZ XZ, or 9).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Mode"
                         command="SetMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Harmonic" />
          <Entry value="1" text="Low Curvature" />
        </EnumerationDomain>
        <Documentation>
          Harmonic: log g minimises its gradient energy; the log-eigenvalues stay within the
          constraints' range. Low Curvature: log g minimises its squared Laplacian; smoother,
          with less metric curvature (fewer forced singular curves), but may overshoot.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoundarySize"
                            command="SetBoundarySize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Target edge length at every boundary vertex; 0: none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InteriorSize"
                            command="SetInteriorSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Target edge length far from the constraints; 0: none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransitionLength"
                            command="SetTransitionLength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Distance over which the constraints blend into the interior size; 0: a tenth of the
          bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Grading"
                            command="SetGrading"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Largest growth of the size per unit length (0.2: the size grows by at most 0.2 per unit
          of distance); 0: no limit.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Constraints">
        <Property name="SelectConstraintArray" />
        <Property name="ConstraintType" />
        <Property name="BoundarySize" />
        <Property name="InteriorSize" />
      </PropertyGroup>
      <PropertyGroup label="Interpolation">
        <Property name="Mode" />
        <Property name="TransitionLength" />
        <Property name="Grading" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MetricFields" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
