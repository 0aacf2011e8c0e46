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

# granmovie_library(TARGET NAME): what every granmovie library shares; makes
# the alias granmovie::NAME (also its name in an installed granmovie's CMake
# package, cmake/granmovie_install.cmake).
# Libraries are shared: the program, the tests and programs built against an
# installed granmovie use one copy, and their private dependencies (OSMesa,
# libav, HDF5, TOML, FreeType) stay private: a consumer links only what a
# library's headers expose (Eigen). Installed, the libraries find each other in
# their own folder ($ORIGIN), so an installed tree can be moved as a whole. The
# SONAME carries the full version: there is no ABI promise between releases.
# -fno-semantic-interposition lets the compiler inline and call directly within
# a library as in a static build (by default a shared library must assume that
# any of its exported functions may be replaced when it is loaded).
function(granmovie_library target name)
  get_target_property(type ${target} TYPE)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  # The public headers are C++20: a consumer gets the standard with the target.
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_20)
  else()
    target_compile_features(${target} PUBLIC cxx_std_20)
    set_target_properties(${target} PROPERTIES
      VERSION ${PROJECT_VERSION}
      SOVERSION ${PROJECT_VERSION}
      INSTALL_RPATH "$ORIGIN")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
  add_library(granmovie::${name} ALIAS ${target})
  set_property(GLOBAL APPEND PROPERTY GRANMOVIE_LIBRARIES ${target})
endfunction()

# granmovie_public_headers(TARGET INTERFACE|PUBLIC DIR): DIR (an include folder
# holding granmovie/...) is TARGET's public include folder in the build tree;
# installed, its headers go to include/ (cmake/granmovie_install.cmake).
function(granmovie_public_headers target scope dir)
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${dir}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_property(GLOBAL APPEND PROPERTY GRANMOVIE_INCLUDE_DIRS ${dir})
endfunction()
