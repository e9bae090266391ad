# Kernel unit tests: one GoogleTest program per kernel file (test<Name>.cxx tests mf<Name>).
# They need no VTK, so the sanitizer build (METRICFIELDS_KERNEL_ONLY) runs exactly these.
file(GLOB MF_CORE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test*.cxx")
foreach(test_source IN LISTS MF_CORE_TESTS)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE MetricFieldsTestSupport MetricFieldsCore GTest::gtest
    GTest::gtest_main)
  target_compile_options(${test_name} PRIVATE ${METRICFIELDS_WARNING_FLAGS})
  target_compile_definitions(${test_name} PRIVATE
    METRICFIELDS_DATA_DIR="${METRICFIELDS_DATA_DIR}")
  gtest_discover_tests(${test_name} TEST_PREFIX "core." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "core")
endforeach()
