cmake_minimum_required(VERSION 3.25)
project(granmovie VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

# Targets carry their own usage requirements; nothing here is set globally
# except the language standard and the output folders.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)
# The build tree has the layout of an installed tree (bin/, lib/,
# share/granmovie/), so the program finds its data files the same way in both
# (render/src/data_files.cpp): nothing of the source tree is compiled in.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(GRANMOVIE_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/granmovie)

option(GRANMOVIE_BUILD_TESTS "Build the GoogleTest suites" ON)
# Sweeps across MPI ranks (granmovie sweep under mpirun or srun): on when an
# MPI is found; without one the program builds and sweeps on one machine.
set(GRANMOVIE_MPI AUTO CACHE STRING "Build sweeps over MPI: AUTO, ON or OFF")
set_property(CACHE GRANMOVIE_MPI PROPERTY STRINGS AUTO ON OFF)
# Instrumented builds, each in a folder of its own (docs/testing.md):
# AddressSanitizer + UndefinedBehaviorSanitizer on our targets (build-asan/,
# tools/test --sanitize), and the libFuzzer targets of tests/fuzz, which need
# clang (build-fuzz/, tools/fuzz).
option(GRANMOVIE_SANITIZE "Build our targets with ASan and UBSan" OFF)
option(GRANMOVIE_FUZZ "Build the libFuzzer targets (tests/fuzz; clang only)" OFF)
if(GRANMOVIE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GRANMOVIE_FUZZ needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang, or use tools/fuzz")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
if(GRANMOVIE_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS C)
elseif(GRANMOVIE_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS C)
endif()

include(cmake/granmovie_helpers.cmake)
include(cmake/granmovie_data.cmake)
include(cmake/granmovie_image_regression.cmake)

add_subdirectory(files)
add_subdirectory(sim)
# Measurements over frames (sees only Frame); the renderer uses its contact rule.
add_subdirectory(analysis)
add_subdirectory(render)
# The scene files compose the physics (sim) with the looks (render): above both.
add_subdirectory(scene)
add_subdirectory(tools)
# The Python module, when pybind11 is found (python/CMakeLists.txt).
add_subdirectory(python)

include(cmake/granmovie_install.cmake)
include(cmake/granmovie_package.cmake)

if(GRANMOVIE_BUILD_TESTS OR GRANMOVIE_FUZZ)
  enable_testing()
endif()
if(GRANMOVIE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GRANMOVIE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
