# The bad-input corpus (badinput.py): exit code, message and no file left behind for every
# hostile input of the CLI. Label `badinput`, so that the sanitizer build can run it too.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "MetricFields: no Python 3 interpreter; the bad-input corpus test is disabled")
  return()
endif()
add_test(NAME badinput.corpus
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/badinput.py"
    "$<TARGET_FILE:metricfields>" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(badinput.corpus PROPERTIES LABELS "badinput;cli" TIMEOUT 300)
