# Test support: the meshes and helpers the tests (and benchWalk) share, in one place.
#   MetricFieldsTestSupport      VTK-free (kernel tests, the sanitizer build, benchmarks):
#                                the Kuhn lattice (mfTestMeshes.h), the InputError check
#                                (mfExpectInputError.h, header-only: GoogleTest)
#   MetricFieldsFilterTestSupport the filter tests: the lattice as a vtkUnstructuredGrid
#                                (mfLatticeGrid.h), running a filter or the CLI and capturing its
#                                errors (mfFilterTesting.h)
add_library(MetricFieldsTestSupport STATIC mfTestMeshes.cxx mfTestMeshes.h mfExpectInputError.h)
target_include_directories(MetricFieldsTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MetricFieldsTestSupport PUBLIC MetricFieldsCore)
target_compile_options(MetricFieldsTestSupport PRIVATE ${METRICFIELDS_WARNING_FLAGS})

if(METRICFIELDS_KERNEL_ONLY)
  return()
endif()
add_library(MetricFieldsFilterTestSupport STATIC
  mfLatticeGrid.cxx mfLatticeGrid.h mfFilterTesting.h)
target_include_directories(MetricFieldsFilterTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The VTK types come through the module's public dependencies (Filters/vtk.module).
target_link_libraries(MetricFieldsFilterTestSupport
  PUBLIC MetricFieldsTestSupport MetricFields::Filters)
target_compile_options(MetricFieldsFilterTestSupport PRIVATE ${METRICFIELDS_WARNING_FLAGS})
