# Instrumentation of our own targets, never of the libraries we link:
#   GRANMOVIE_SANITIZE or GRANMOVIE_FUZZ: AddressSanitizer (with LeakSanitizer)
#     and UndefinedBehaviorSanitizer; undefined behaviour aborts (no recovery),
#     so that any report fails the test or is a fuzzer's finding.
#   GRANMOVIE_FUZZ: libFuzzer's coverage counters as well (fuzzer-no-link: the
#     libFuzzer runtime itself is linked only into tests/fuzz's targets).
# Nothing is added otherwise. Every target of ours links granmovie::warnings,
# which carries this along, so no CMAKE_CXX_FLAGS are set.
add_library(granmovie_instrumentation INTERFACE)
if(GRANMOVIE_SANITIZE OR GRANMOVIE_FUZZ)
  target_compile_options(granmovie_instrumentation INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(granmovie_instrumentation INTERFACE -fsanitize=address,undefined)
endif()
if(GRANMOVIE_FUZZ)
  target_compile_options(granmovie_instrumentation INTERFACE -fsanitize=fuzzer-no-link)
endif()
add_library(granmovie::instrumentation ALIAS granmovie_instrumentation)

# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(granmovie_warnings INTERFACE)
target_compile_options(granmovie_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
target_link_libraries(granmovie_warnings INTERFACE granmovie::instrumentation)
add_library(granmovie::warnings ALIAS granmovie_warnings)

# TempDir (tests/support/temp_dir.hpp): a unique temporary folder per test or benchmark.
add_library(granmovie_temp_dir INTERFACE)
target_include_directories(granmovie_temp_dir INTERFACE ${PROJECT_SOURCE_DIR}/tests/support)
add_library(granmovie::temp_dir ALIAS granmovie_temp_dir)

# granmovie_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [TIMEOUT s])
# One GoogleTest executable, registered test by test with ctest (gtest_discover_tests),
# so `ctest -L long` and `ctest -LE long` select by label.
include(GoogleTest OPTIONAL)
function(granmovie_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main granmovie::warnings granmovie::temp_dir ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set(properties TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ${properties}
    DISCOVERY_TIMEOUT 60)
endfunction()
