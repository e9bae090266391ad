# libFuzzer targets (METRICFIELDS_BUILD_FUZZERS, clang only): the readers of user files and the
# conversion of user metric arrays, each built from its harness and the VTK-free sources it
# fuzzes, with AddressSanitizer and UndefinedBehaviorSanitizer. See README.md here for how to run
# them; ctest (label "fuzz") runs each for METRICFIELDS_FUZZ_SECONDS from its seed corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "METRICFIELDS_BUILD_FUZZERS needs clang (libFuzzer): configure with "
    "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
set(METRICFIELDS_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")
set(mf_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
set(core "${PROJECT_SOURCE_DIR}/Filters/Core")
set(cli "${PROJECT_SOURCE_DIR}/Wrapping/CommandLine")
set(corpus_work "${CMAKE_CURRENT_BINARY_DIR}/corpus")
set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
file(MAKE_DIRECTORY "${artifacts}")

# mf_fuzz_target(<name> [DICT <file>] SOURCES <source under test>...): Testing/Fuzz/<name>.cxx,
# its seed corpus Testing/Fuzz/corpus/<name> and optionally a dictionary of the format's words.
function(mf_fuzz_target name)
  cmake_parse_arguments(F "" "DICT" "SOURCES" ${ARGN})
  add_executable(${name} ${name}.cxx ${F_SOURCES})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${core}" "${cli}")
  target_link_libraries(${name} PRIVATE Eigen3::Eigen)
  target_compile_options(${name} PRIVATE ${mf_fuzz_flags} ${METRICFIELDS_WARNING_FLAGS})
  target_link_options(${name} PRIVATE ${mf_fuzz_flags})
  set(dict)
  if(F_DICT)
    set(dict "-dict=${CMAKE_CURRENT_SOURCE_DIR}/${F_DICT}")
  endif()
  file(MAKE_DIRECTORY "${corpus_work}/${name}")
  # New inputs go to the build tree's corpus; the checked-in seeds are only read.
  add_test(NAME fuzz.${name}
    COMMAND ${name} -max_total_time=${METRICFIELDS_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
      -print_final_stats=1 ${dict} -artifact_prefix=${artifacts}/${name}-
      "${corpus_work}/${name}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz"
    TIMEOUT 0 ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

# What the file readers and writers share (atomic writes, protected inputs, file checks).
set(file_io "${core}/mfAtomicFile.cxx" "${core}/mfInputFile.cxx")
mf_fuzz_target(fuzzMedit DICT medit.dict SOURCES "${core}/mfMedit.cxx" ${file_io})
mf_fuzz_target(fuzzFra DICT framefiles.dict SOURCES "${core}/mfFrameFiles.cxx" ${file_io})
mf_fuzz_target(fuzzPerm DICT framefiles.dict SOURCES "${core}/mfFrameFiles.cxx" ${file_io})
mf_fuzz_target(fuzzSegments DICT segments.dict SOURCES "${cli}/mfcliSegmentFile.cxx" ${file_io})
mf_fuzz_target(fuzzMetricArray SOURCES "${core}/mfMetric.cxx")
add_custom_target(metricfields_fuzzers
  DEPENDS fuzzMedit fuzzFra fuzzPerm fuzzSegments fuzzMetricArray)
