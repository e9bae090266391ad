# cmake -P script: runs PROGRAM with ARGUMENTS ("|"-separated), checks the exit code and optional
# output patterns.
#   -DPROGRAM=... -DARGUMENTS=a|b|c -DCODE=<int> [-DSTDOUT_REGEX=...] [-DSTDERR_REGEX=...] [-DWORKDIR=...]
string(REPLACE "|" ";" arguments "${ARGUMENTS}")
if(WORKDIR)
  file(MAKE_DIRECTORY "${WORKDIR}")
endif()
execute_process(COMMAND "${PROGRAM}" ${arguments} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
  WORKING_DIRECTORY "${WORKDIR}")
if(NOT rc STREQUAL "${CODE}")
  message(FATAL_ERROR "exit code ${rc}, expected ${CODE}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  message(FATAL_ERROR "stdout does not match '${STDOUT_REGEX}':\n${out}")
endif()
if(STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  message(FATAL_ERROR "stderr does not match '${STDERR_REGEX}':\n${err}")
endif()
if(err MATCHES "Segmentation|Aborted|terminate called")
  message(FATAL_ERROR "crash:\n${err}")
endif()
