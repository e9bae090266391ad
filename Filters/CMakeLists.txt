# The MetricFields VTK module: one thin vtkAlgorithm per pipeline stage, wrapping the mf kernel.
set(classes
  vtkMFMeditReader
  vtkMFTetrahedralize
  vtkMFMetricField
  vtkMFMetricDesign
  vtkMFMetricCurvature
  vtkMFConnection
  vtkMFFrameGlyphs
  vtkMFFrameStreamlines
  vtkMFRotationCoefficients
  vtkMFFrameField
  vtkMFSingularities
  vtkMFAdaptiveFrameField
  )

# Internal helpers shared by the filters, the CLI and the tests (not wrapped, not installed).
set(private_sources
  vtkMFArrays.cxx vtkMFTetMeshConversion.cxx vtkMFFrameGridSampling.cxx vtkMFThreads.cxx
  vtkMFProgress.cxx vtkMFFrameOptimizerOptions.cxx vtkMFSingularGraphOutput.cxx
  vtkMFVoxelLayout.cxx)
set(private_headers vtkMFArrays.h vtkMFTetMeshConversion.h vtkMFFrameGridSampling.h vtkMFThreads.h
  vtkMFProgress.h vtkMFFrameOptimizerOptions.h vtkMFSingularGraphOutput.h vtkMFVoxelLayout.h)

vtk_module_add_module(MetricFields::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(MetricFields::Filters
  PRIVATE "$<BUILD_INTERFACE:MetricFieldsCore>" "$<BUILD_INTERFACE:TetGen::TetGen>")
vtk_module_compile_options(MetricFields::Filters PRIVATE ${METRICFIELDS_WARNING_FLAGS})
