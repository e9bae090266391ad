# Filter tests: GoogleTest programs that drive the vtkAlgorithms (Test<Name>.cxx).
file(GLOB MF_FILTER_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach(test_source IN LISTS MF_FILTER_TESTS)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE MetricFieldsFilterTestSupport MetricFields::Filters
    MetricFieldsCore
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOLegacy
    VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources GTest::gtest GTest::gtest_main)
  target_compile_options(${test_name} PRIVATE ${METRICFIELDS_WARNING_FLAGS})
  target_compile_definitions(${test_name} PRIVATE
    METRICFIELDS_DATA_DIR="${METRICFIELDS_DATA_DIR}"
    METRICFIELDS_CLI="$<TARGET_FILE:metricfields>")
  gtest_discover_tests(${test_name} TEST_PREFIX "filters." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "filters")
endforeach()
