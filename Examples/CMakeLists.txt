# Example programs reproducing the thesis's experiments, and the scene library they share with
# the rendered-image regression tests (Testing/Rendering).
set(MF_RENDER_MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle VTK::IOImage VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling
  VTK::FiltersSources)

add_library(MetricFieldsScenes STATIC Cxx/mfScenes.cxx Cxx/mfScenes.h)
target_include_directories(MetricFieldsScenes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
target_link_libraries(MetricFieldsScenes PUBLIC MetricFields::Filters ${MF_RENDER_MODULES})
target_compile_options(MetricFieldsScenes PRIVATE ${METRICFIELDS_WARNING_FLAGS})
set_target_properties(MetricFieldsScenes PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The scene code creates render windows: it needs the OpenGL object-factory overrides.
vtk_module_autoinit(TARGETS MetricFieldsScenes MODULES ${MF_RENDER_MODULES})

file(GLOB MF_EXAMPLES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/mfExample*.cxx")
foreach(example_source IN LISTS MF_EXAMPLES)
  get_filename_component(example "${example_source}" NAME_WE)
  add_executable(${example} ${example_source})
  target_link_libraries(${example} PRIVATE MetricFieldsScenes VTK::IOXML VTK::CommonSystem)
  target_compile_options(${example} PRIVATE ${METRICFIELDS_WARNING_FLAGS})
  vtk_module_autoinit(TARGETS ${example} MODULES ${MF_RENDER_MODULES})
endforeach()
