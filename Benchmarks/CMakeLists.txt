# Benchmark programs (not tests: nothing here asserts timings). Run them by hand from the build
# tree, e.g. <build>/bin/benchWalk, <build>/bin/benchCoefficients (each file's header says what it
# measures and prints). One program per bench*.cxx.

# benchCoefficients: rotation coefficients through vtkMFRotationCoefficients.
# benchCommon.h (the command line, threads, mesh input, clocks, peak memory) is shared by the
# coefficients and pipeline benchmarks.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/benchCoefficients.cxx")
  add_executable(benchCoefficients benchCoefficients.cxx)
  target_link_libraries(benchCoefficients PRIVATE MetricFields::Filters MetricFieldsCore
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  target_compile_definitions(benchCoefficients PRIVATE
    METRICFIELDS_DATA_DIR="${METRICFIELDS_DATA_DIR}")
  target_compile_options(benchCoefficients PRIVATE ${METRICFIELDS_WARNING_FLAGS})
endif()

# benchWalk: the exact segment walk against vtkStaticCellLocator + an exact filter and CGAL's
# Triangulation_3 segment traverser. CGAL (Debian libcgal-dev) is optional: without it the CGAL
# column is skipped.
find_package(CGAL QUIET)
add_executable(benchWalk benchWalk.cxx)
target_link_libraries(benchWalk PRIVATE MetricFieldsTestSupport MetricFieldsCore
  MetricFields::Filters VTK::CommonCore VTK::CommonDataModel Threads::Threads)
# The exact reference and the lattice / segment-class generators are shared with the tests.
target_include_directories(benchWalk PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx/Core")
target_compile_definitions(benchWalk PRIVATE METRICFIELDS_DATA_DIR="${METRICFIELDS_DATA_DIR}")
target_compile_options(benchWalk PRIVATE ${METRICFIELDS_WARNING_FLAGS})
if(CGAL_FOUND)
  target_link_libraries(benchWalk PRIVATE CGAL::CGAL)
  target_compile_definitions(benchWalk PRIVATE METRICFIELDS_HAVE_CGAL)
  message(STATUS "benchWalk: with CGAL ${CGAL_VERSION}")
else()
  message(STATUS "benchWalk: CGAL not found, its comparison is skipped")
endif()

add_executable(benchPipeline benchPipeline.cxx)
target_link_libraries(benchPipeline PRIVATE MetricFields::Filters MetricFieldsCore
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_compile_definitions(benchPipeline PRIVATE
  METRICFIELDS_DATA_DIR="${METRICFIELDS_DATA_DIR}")
target_compile_options(benchPipeline PRIVATE ${METRICFIELDS_WARNING_FLAGS})
