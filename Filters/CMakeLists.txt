# The MetricFields VTK module: one thin vtkAlgorithm per pipeline stage, wrapping the mf kernel.
set(classes
  vtkMFMeditReader
  )

vtk_module_add_module(MetricFields::Filters CLASSES ${classes})
vtk_module_link(MetricFields::Filters PRIVATE "$<BUILD_INTERFACE:MetricFieldsCore>"
  "$<BUILD_INTERFACE:TetGen::TetGen>")
vtk_module_compile_options(MetricFields::Filters PRIVATE ${METRICFIELDS_WARNING_FLAGS})
