# ParaView plugin tests: the same script under pvpython and pvbatch (each run costs a few seconds
# of ParaView start-up, so everything is checked in this one script).
if(NOT METRICFIELDS_USE_PARAVIEW OR NOT METRICFIELDS_WRAP_PYTHON OR NOT METRICFIELDS_PARAVIEW_PLUGIN_FILE)
  return()
endif()
find_program(METRICFIELDS_PVPYTHON NAMES pvpython DOC "ParaView's Python interpreter")
find_program(METRICFIELDS_PVBATCH NAMES pvbatch DOC "ParaView's batch Python interpreter")

set(mf_env
  "METRICFIELDS_PLUGIN=${METRICFIELDS_PARAVIEW_PLUGIN_FILE}"
  "METRICFIELDS_PLUGIN_XML_DIR=${PROJECT_SOURCE_DIR}/Wrapping/ParaView/Plugin/proxies"
  "METRICFIELDS_DATA_DIR=${METRICFIELDS_DATA_DIR}"
  # The files of `metricfields run` must open in ParaView (TestPlugin.py writes them with it).
  "METRICFIELDS_CLI=$<TARGET_FILE:metricfields>"
  # The metricfields package (import check from pvpython) and the shared numpy references.
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${METRICFIELDS_PYTHON_DESTINATION}:${PROJECT_SOURCE_DIR}/Testing/Python"
  # ParaView must not autoload plugins of whoever runs the tests (--dr skips their settings).
  "PV_PLUGIN_PATH=")

foreach(program pvpython pvbatch)
  string(TOUPPER "${program}" upper)
  if(NOT METRICFIELDS_${upper})
    message(WARNING "MetricFields: ${program} not found; its plugin test is disabled")
    continue()
  endif()
  add_test(NAME paraview.plugin.${program}
    COMMAND "${METRICFIELDS_${upper}}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/TestPlugin.py")
  set_tests_properties(paraview.plugin.${program} PROPERTIES
    LABELS "paraview"
    ENVIRONMENT "${mf_env}"
    TIMEOUT 120)
endforeach()
