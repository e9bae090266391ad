# Installs MetricFields into a scratch prefix and builds an outside project against it with
# find_package(MetricFields), then runs that program.
add_test(NAME install.find_package
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
    -DVTK_DIR=${VTK_DIR}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
set_tests_properties(install.find_package PROPERTIES LABELS "install" TIMEOUT 600)
