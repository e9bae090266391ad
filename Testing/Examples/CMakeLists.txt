# Smoke tests of the example scripts (Examples/Python, Examples/ParaView) at a tiny depth: the
# whole pipeline runs, files and pictures are written, and the Python example's numpy checks
# (closed-form metric, g-orthonormal frames, energy and curve bookkeeping, closed-form transports
# where the piecewise-linear metric is constant or diag(h(z), 1, h(z)), energy 0 and no curves for
# A = I, the same result as the C++ example) must pass. They render, so they need an X server:
# scripts/test.sh runs ctest under xvfb-run. Label "examples".
if(NOT METRICFIELDS_WRAP_PYTHON)
  return()
endif()
find_program(METRICFIELDS_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
  DOC "Python interpreter that sees the vtkmodules this build uses")
set(mf_examples "${PROJECT_SOURCE_DIR}/Examples")
set(mf_out "${CMAKE_CURRENT_BINARY_DIR}/out")
set(mf_pythonpath "PYTHONPATH=${CMAKE_BINARY_DIR}/${METRICFIELDS_PYTHON_DESTINATION}")
file(MAKE_DIRECTORY "${mf_out}/cxx") # mfExampleThesis writes into an existing folder only

if(METRICFIELDS_PYTHON_EXECUTABLE)
  # The C++ example's run that the Python layers2d run must reproduce (--compare-with).
  set(mf_layers2d_args --experiment layers2d --k 10 --depth 3 --steps 30)
  add_test(NAME examples.cxx.layers2d
    COMMAND mfExampleThesis ${mf_layers2d_args} --out "${mf_out}/cxx")
  set_tests_properties(examples.cxx.layers2d PROPERTIES
    LABELS "examples"
    FIXTURES_SETUP mf_examples_cxx
    TIMEOUT 300)

  # examples.python.<name> runs thesis_experiments.py with the given arguments (depth 2 = 8^3
  # voxels, 3 = 16^3: seconds each). layers2d at depth 3: with the recovered scheme no depth-2
  # pair of the middle layer avoids the tets around the layer planes, so its rotation-about-y
  # check would not run.
  function(mf_python_example name)
    add_test(NAME examples.python.${name}
      COMMAND "${METRICFIELDS_PYTHON_EXECUTABLE}" -B "${mf_examples}/Python/thesis_experiments.py"
        ${ARGN} --verbose --out "${mf_out}/python")
    set_tests_properties(examples.python.${name} PROPERTIES
      LABELS "examples"
      ENVIRONMENT "${mf_pythonpath}"
      TIMEOUT 300)
  endfunction()
  mf_python_example(constant --experiment constant --depth 2 --steps 50)
  mf_python_example(layers2d ${mf_layers2d_args} --compare-with "${mf_out}/cxx")
  mf_python_example(octopus --experiment constant --mesh "${METRICFIELDS_DATA_DIR}/octopus-low.mesh"
    --depth 2 --steps 30)
  set_tests_properties(examples.python.layers2d PROPERTIES FIXTURES_REQUIRED mf_examples_cxx)
else()
  message(WARNING "MetricFields: /usr/bin/python3 not found; the Python example test is disabled")
endif()

if(METRICFIELDS_USE_PARAVIEW AND METRICFIELDS_PARAVIEW_PLUGIN_FILE)
  find_program(METRICFIELDS_PVBATCH NAMES pvbatch DOC "ParaView's batch Python interpreter")
  if(METRICFIELDS_PVBATCH)
    add_test(NAME examples.paraview
      COMMAND "${METRICFIELDS_PVBATCH}" "${mf_examples}/ParaView/thesis_figures.py"
        --out "${mf_out}/paraview" --depth 2 --steps 30
        --plugin "${METRICFIELDS_PARAVIEW_PLUGIN_FILE}")
    set_tests_properties(examples.paraview PROPERTIES
      LABELS "examples"
      # Neither the plugins nor the settings of whoever runs the tests.
      ENVIRONMENT "PV_PLUGIN_PATH=;PARAVIEW_USER_SETTINGS_DIR=${CMAKE_CURRENT_BINARY_DIR}/settings"
      TIMEOUT 300)
  else()
    message(STATUS "MetricFields: pvbatch not found; the ParaView example test is disabled")
  endif()
endif()
