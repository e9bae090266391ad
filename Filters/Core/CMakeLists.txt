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
