# Filter tests: GoogleTest programs that drive the vtkAlgorithms (Test<Name>.cxx). As for the tests
# of a VTK module, vtk_module_test_executable links each to the module and its TEST_DEPENDS
# (Filters/vtk.module) and runs the autoinit; it takes the module from _vtk_build_test, which
# vtk_module_build sets only for test directories it adds itself.
set(_vtk_build_test MetricFields::Filters)
file(GLOB MF_FILTER_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach(test_source IN LISTS MF_FILTER_TESTS)
  get_filename_component(test_name "${test_source}" NAME_WE)
  vtk_module_test_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE MetricFieldsFilterTestSupport MetricFieldsCore
    GTest::gtest GTest::gtest_main)
  target_compile_options(${test_name} PRIVATE ${METRICFIELDS_WARNING_FLAGS})
  target_compile_definitions(${test_name} PRIVATE
    METRICFIELDS_DATA_DIR="${METRICFIELDS_DATA_DIR}"
    METRICFIELDS_CLI="$<TARGET_FILE:metricfields>")
  gtest_discover_tests(${test_name} TEST_PREFIX "filters." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "filters")
endforeach()
