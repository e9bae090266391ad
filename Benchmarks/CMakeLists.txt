# Benchmark programs (not tests: nothing here asserts timings). Run them by hand from the build
# tree, e.g. <build>/bin/benchWalk, <build>/bin/benchCoefficients (each file's header says what it
# measures and prints). One program per bench*.cxx; benchCommon.h (the command line, threads,
# mesh input, clocks, peak memory) is shared by the coefficients, pipeline and I/O benchmarks.

# bench<Name>.cxx -> the program bench<Name>, linked with the filters, the kernel and `ARGN`.
function(mf_add_benchmark name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE MetricFields::Filters MetricFieldsCore
    VTK::CommonCore VTK::CommonDataModel ${ARGN})
  target_compile_definitions(${name} PRIVATE METRICFIELDS_DATA_DIR="${METRICFIELDS_DATA_DIR}")
  target_compile_options(${name} PRIVATE ${METRICFIELDS_WARNING_FLAGS})
endfunction()

# benchCoefficients: rotation coefficients through vtkMFRotationCoefficients.
mf_add_benchmark(benchCoefficients VTK::CommonExecutionModel)

# benchPipeline: metric, coefficients, frames and singularities, stage by stage.
mf_add_benchmark(benchPipeline VTK::CommonExecutionModel)

# benchWalk: the exact segment walk against vtkStaticCellLocator + an exact filter and CGAL's
# Triangulation_3 segment traverser. CGAL (Debian libcgal-dev) is optional: without it the CGAL
# column is skipped.
find_package(CGAL QUIET)
mf_add_benchmark(benchWalk MetricFieldsTestSupport Threads::Threads)
# The exact reference and the lattice / segment-class generators are shared with the tests.
target_include_directories(benchWalk PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx/Core")
if(CGAL_FOUND)
  target_link_libraries(benchWalk PRIVATE CGAL::CGAL)
  target_compile_definitions(benchWalk PRIVATE METRICFIELDS_HAVE_CGAL)
  message(STATUS "benchWalk: with CGAL ${CGAL_VERSION}")
else()
  message(STATUS "benchWalk: CGAL not found, its comparison is skipped")
endif()

# benchIO: write / read time and size of a depth-5 frames image per XML writer setting, with the
# CLI's own setting (Wrapping/CommandLine/mfcliXMLWriter.h, header-only).
mf_add_benchmark(benchIO VTK::CommonExecutionModel VTK::IOXML)
target_include_directories(benchIO PRIVATE "${CMAKE_SOURCE_DIR}/Wrapping/CommandLine")

# benchMetricDesign: metric design (harmonic, low-curvature) and the curvature map on a tet mesh.
mf_add_benchmark(benchMetricDesign VTK::CommonExecutionModel)

# benchDiscretisation: the study of docs/discretisation.md (accuracy of the four connection
# schemes against exact references under refinement, their effect on the frame field, their cost);
# scripts/discretisation-study.sh runs it and plots the results.
mf_add_benchmark(benchDiscretisation MetricFieldsTestSupport VTK::CommonExecutionModel
  VTK::FiltersGeometry)
