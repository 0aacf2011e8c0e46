# libFuzzer targets (GRANMOVIE_FUZZ=ON, clang only; tools/fuzz builds them in
# build-fuzz/ and runs them). Each feeds one kind of untrusted input to the
# library that parses it; the libraries are built with ASan, UBSan and
# libFuzzer's coverage (granmovie::instrumentation), the targets link the
# libFuzzer runtime. docs/testing.md says what each covers.
#
# A ctest per target (label "fuzz;long") runs it for 60 s through
# run_fuzzer.sh, from its seed corpus (corpus/<target>, read only: new inputs
# go to a fresh temporary folder), with libFuzzer's own bounds on memory
# (-rss_limit_mb, -malloc_limit_mb) and on the time of one input (-timeout).
# An input that fails is kept in <build>/fuzz/artifacts/.
set(in_temp_dir ${PROJECT_SOURCE_DIR}/tests/support/in_temp_dir.sh)
set(artifacts ${PROJECT_BINARY_DIR}/fuzz/artifacts)
file(MAKE_DIRECTORY ${artifacts})

# granmovie_add_fuzzer(NAME SOURCES... MAX_LEN bytes [LIBS ...])
# Seeds in corpus/NAME, a libFuzzer dictionary in NAME.dict if there is one.
# The target's libFuzzer options are also written to <build>/fuzz/NAME.options
# (one a line), which tools/fuzz reads: the ctest and the script run alike.
function(granmovie_add_fuzzer name)
  cmake_parse_arguments(ARG "" "MAX_LEN" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE granmovie::warnings granmovie::temp_dir ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set(options -max_len=${ARG_MAX_LEN} -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10
              -artifact_prefix=${artifacts}/${name}-)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  list(JOIN options "\n" lines)
  file(WRITE ${PROJECT_BINARY_DIR}/fuzz/${name}.options "${lines}\n")
  add_test(NAME fuzz.${name}
    COMMAND ${in_temp_dir} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}>
            ${PROJECT_BINARY_DIR}/fuzz/${name}.options 60 @TMP@ ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz;long" TIMEOUT 300 RUN_SERIAL TRUE)
  add_dependencies(fuzz ${name})
endfunction()

add_custom_target(fuzz)  # cmake --build build-fuzz --target fuzz: every target below
granmovie_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cpp MAX_LEN 8192 LIBS granmovie::scene)
granmovie_add_fuzzer(fuzz_run_file SOURCES fuzz_run_file.cpp MAX_LEN 65536 LIBS granmovie::io granmovie::scene HDF5::HDF5)
granmovie_add_fuzzer(fuzz_png SOURCES fuzz_png.cpp MAX_LEN 16384 LIBS granmovie::render)
granmovie_add_fuzzer(fuzz_sweep SOURCES fuzz_sweep.cpp MAX_LEN 8192 LIBS granmovie::scene)
