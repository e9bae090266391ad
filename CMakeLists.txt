cmake_minimum_required(VERSION 3.16)
project(MetricFields VERSION 0.1.0 LANGUAGES C CXX)

# MetricFields: frame fields for hexahedral meshing in a user-defined metric.
#
# Configurations:
#   default                        ParaView 5.11's bundled VTK (one build serves C++, Python, plugin)
#   -DMETRICFIELDS_USE_PARAVIEW=OFF plain VTK >= 9.1 (no plugin)
#   -DMETRICFIELDS_KERNEL_ONLY=ON   only the VTK-free kernel and its unit tests
#   -DMETRICFIELDS_BUILD_FUZZERS=ON the libFuzzer targets of Testing/Fuzz (clang; scripts/fuzz.sh)

option(METRICFIELDS_USE_PARAVIEW "Build against ParaView's bundled VTK and build the plugin" ON)
option(METRICFIELDS_KERNEL_ONLY "Build only the VTK-free kernel and its tests" OFF)
option(METRICFIELDS_WRAP_PYTHON "Build the metricfields Python package" ON)
option(METRICFIELDS_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(METRICFIELDS_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
option(BUILD_TESTING "Build the tests" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(METRICFIELDS_WARNING_FLAGS -Wall -Wextra)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TetGen REQUIRED)
find_package(Threads REQUIRED)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

set(METRICFIELDS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data")
add_subdirectory(Filters/Core)
if(METRICFIELDS_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(Testing/Fuzz)
endif()

if(METRICFIELDS_KERNEL_ONLY)
  if(BUILD_TESTING)
    add_subdirectory(Testing) # the test support and the kernel tests only
  endif()
  return()
endif()

# ---------------------------------------------------------------------------------------------
# VTK. find_package(VTK) must happen once, here, with every component any target or test uses.
if(METRICFIELDS_USE_PARAVIEW)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
endif()
set(METRICFIELDS_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonSystem CommonMisc CommonTransforms
  FiltersCore FiltersGeneral FiltersGeometry FiltersSources FiltersFlowPaths FiltersModeling
  IOCore IOLegacy IOXML IOGeometry IOPLY IOImage
  ImagingCore jsoncpp
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  TestingCore TestingRendering)
if(METRICFIELDS_WRAP_PYTHON)
  list(APPEND METRICFIELDS_VTK_COMPONENTS Python)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS ${METRICFIELDS_VTK_COMPONENTS})
message(STATUS "MetricFields: using VTK ${VTK_VERSION} from ${VTK_DIR}")

set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# With tests the module's TEST_DEPENDS (Filters/vtk.module) are required like its DEPENDS; the
# filter tests link the module and them (Testing/Cxx/Filters). They live under Testing/, not in
# Filters/Testing, so vtk_module_build does not add them itself (TEST_DIRECTORY_NAME NONE).
if(BUILD_TESTING)
  set(metricfields_enable_tests ON)
else()
  set(metricfields_enable_tests OFF)
endif()
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES MetricFields::Filters
  PROVIDES_MODULES metricfields_modules
  REQUIRES_MODULES metricfields_required_modules
  ENABLE_TESTS ${metricfields_enable_tests})
foreach(module IN LISTS metricfields_required_modules)
  if(NOT TARGET ${module})
    message(FATAL_ERROR "MetricFields needs ${module}: add it to METRICFIELDS_VTK_COMPONENTS")
  endif()
endforeach()
set(METRICFIELDS_LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/MetricFields")
vtk_module_build(
  MODULES ${metricfields_modules}
  INSTALL_EXPORT MetricFields
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/MetricFields"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MetricFields"
  LICENSE_DESTINATION "${METRICFIELDS_LICENSE_DESTINATION}"
  TEST_DIRECTORY_NAME NONE
  VERSION "${PROJECT_VERSION}")
# vtk.module's LICENSE_FILES would need VTK >= 9.2; install the license directly instead.
install(FILES LICENSE DESTINATION "${METRICFIELDS_LICENSE_DESTINATION}")

add_subdirectory(Wrapping/CommandLine)
if(METRICFIELDS_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif()
if(METRICFIELDS_USE_PARAVIEW AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/ParaView/CMakeLists.txt")
  add_subdirectory(Wrapping/ParaView)
endif()

# Package config so that outside projects can find_package(MetricFields).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/MetricFieldsConfig.cmake.in
  "${CMAKE_BINARY_DIR}/MetricFieldsConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MetricFields")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/MetricFieldsConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/MetricFieldsConfig.cmake"
  "${CMAKE_BINARY_DIR}/MetricFieldsConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MetricFields")
install(EXPORT MetricFields NAMESPACE MetricFields:: FILE MetricFieldsTargets.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MetricFields")

add_subdirectory(Examples)
if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
if(METRICFIELDS_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/CMakeLists.txt")
  if(NOT TARGET MetricFieldsTestSupport)
    add_subdirectory(Testing/Support) # benchWalk shares the test meshes
  endif()
  add_subdirectory(Benchmarks)
endif()
