# Python tests: the `metricfields` package from the system interpreter with ParaView's vtkmodules.
# /usr/bin/python3 on purpose: a python3 earlier on PATH (pyenv, a venv) cannot see Debian's
# vtkmodules (python3-paraview, scripts/deps.sh). Override with -DMETRICFIELDS_PYTHON_EXECUTABLE=...
if(NOT METRICFIELDS_WRAP_PYTHON)
  return()
endif()
find_program(METRICFIELDS_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
  DOC "Python interpreter that sees the vtkmodules this build uses")
if(NOT METRICFIELDS_PYTHON_EXECUTABLE)
  message(WARNING "MetricFields: /usr/bin/python3 not found; Python tests disabled")
  return()
endif()

set(MF_PYTHONPATH "${CMAKE_BINARY_DIR}/${METRICFIELDS_PYTHON_DESTINATION}")
add_test(NAME python.filters
  COMMAND "${METRICFIELDS_PYTHON_EXECUTABLE}" -B
    "${CMAKE_CURRENT_SOURCE_DIR}/TestMetricFields.py" -v)
set_tests_properties(python.filters PROPERTIES
  LABELS "python"
  ENVIRONMENT "PYTHONPATH=${MF_PYTHONPATH};METRICFIELDS_DATA_DIR=${METRICFIELDS_DATA_DIR}"
  TIMEOUT 120)
