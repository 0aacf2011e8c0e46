# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(granmovie_warnings INTERFACE)
target_compile_options(granmovie_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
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
