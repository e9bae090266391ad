# Rendered-image regression tests (need an X server: scripts/test.sh runs ctest under xvfb-run).
# Each scene is compared with Testing/Baseline/<scene>.png; "<scene>.perturbed" renders the same
# scene with the camera turned by 4 degrees and must fail against that baseline.
# Regenerate baselines with:  bash scripts/update-baselines.sh
add_executable(TestRenderScenes TestRenderScenes.cxx)
target_link_libraries(TestRenderScenes PRIVATE MetricFieldsScenes VTK::TestingRendering)
target_compile_options(TestRenderScenes PRIVATE ${METRICFIELDS_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TestRenderScenes MODULES ${MF_RENDER_MODULES} VTK::TestingRendering)

set(MF_RENDER_SCENES metric-slice metric-slice-radial glyphs-layers2d streamlines-layers2d singularities-layers2d)
set(baseline_dir "${CMAKE_SOURCE_DIR}/Testing/Baseline")
set(temp_dir "${CMAKE_CURRENT_BINARY_DIR}/images")
file(MAKE_DIRECTORY "${temp_dir}")
foreach(scene IN LISTS MF_RENDER_SCENES)
  add_test(NAME render.${scene}
    COMMAND TestRenderScenes ${scene} -V "${baseline_dir}/${scene}.png" -T "${temp_dir}")
  add_test(NAME render.${scene}.perturbed
    COMMAND TestRenderScenes ${scene} --perturb -V "${baseline_dir}/${scene}.png" -T "${temp_dir}")
  set_tests_properties(render.${scene} PROPERTIES LABELS "render")
  set_tests_properties(render.${scene}.perturbed PROPERTIES LABELS "render" WILL_FAIL TRUE)
endforeach()
