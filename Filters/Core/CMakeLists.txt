# The VTK-free kernel: namespace mf, Eigen types, TetGen's exact predicates.
# A static, position-independent library linked into the VTK module, the CLI and the unit tests.
# One file per idea, named after it (see README "Where each step lives").
file(GLOB MF_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mf*.cxx")
file(GLOB MF_CORE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mf*.h")
add_library(MetricFieldsCore STATIC ${MF_CORE_SOURCES} ${MF_CORE_HEADERS})
set_target_properties(MetricFieldsCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(MetricFieldsCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(MetricFieldsCore PUBLIC Eigen3::Eigen Threads::Threads PRIVATE TetGen::TetGen)
target_compile_options(MetricFieldsCore PRIVATE ${METRICFIELDS_WARNING_FLAGS})
# The batched D(R) v takes square roots of non-negative numbers only: without errno bookkeeping
# the compiler can use SIMD square roots there (the same IEEE results, about 8 % faster).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/mfWignerBatch.cxx PROPERTIES
    COMPILE_OPTIONS -fno-math-errno)
endif()
