# The `metricfields` command-line tool. Subcommands register themselves (mfcli.h), so adding one
# means adding a file mfcli<Name>.cxx here.
file(GLOB MF_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mfcli*.cxx")
add_executable(metricfields ${MF_CLI_SOURCES} mfcli.h)
target_link_libraries(metricfields PRIVATE MetricFields::Filters MetricFieldsCore
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::IOCore VTK::IOLegacy VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::FiltersCore VTK::jsoncpp)
target_compile_definitions(metricfields PRIVATE METRICFIELDS_VERSION="${PROJECT_VERSION}")
target_compile_options(metricfields PRIVATE ${METRICFIELDS_WARNING_FLAGS})
set_target_properties(metricfields PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS metricfields RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
