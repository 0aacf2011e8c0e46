# The Python module `granmovie` (docs/python.md): a package folder holding the
# compiled extension _granmovie (pybind11) and the pure-Python rest
# (__init__.py, its type stubs). Built when pybind11 is found; without it the
# rest of granmovie builds as before.
#
# Debian's pybind11-dev and NumPy belong to Debian's Python, /usr/bin/python3;
# another python3 first on PATH (pyenv, a venv) would give a module of another
# ABI or without NumPy, so that one is chosen unless Python3_EXECUTABLE is given.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "granmovie Python module: off (needs python3-dev and pybind11-dev)")
  return()
endif()
message(STATUS "granmovie Python module: on (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

# Installed into the prefix's Python folder, Debian's layout under /usr
# (lib/python3/dist-packages, on Debian's sys.path); another prefix is put
# on PYTHONPATH. A path relative to the prefix, so the tree stays movable.
set(GRANMOVIE_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where cmake --install puts the granmovie Python package, relative to the prefix")

# The package in the build tree: build/python/granmovie/ (PYTHONPATH=build/python).
set(package_dir ${PROJECT_BINARY_DIR}/python/granmovie)
pybind11_add_module(granmovie_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/frames.cpp
  src/scenes.cpp
  src/simulations.cpp
  src/observables.cpp
  src/run_files.cpp
  src/images.cpp)
target_link_libraries(granmovie_python PRIVATE granmovie::sim granmovie::scene granmovie::io granmovie::render
  granmovie::files granmovie::warnings)
# Installed, the extension finds the libraries from its own folder.
file(RELATIVE_PATH lib_from_package ${CMAKE_INSTALL_PREFIX}/${GRANMOVIE_PYTHON_DIR}/granmovie ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(granmovie_python PROPERTIES
  OUTPUT_NAME _granmovie
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  INSTALL_RPATH "$ORIGIN/${lib_from_package}")

set(python_files __init__.py __init__.pyi py.typed)
foreach(f IN LISTS python_files)
  configure_file(granmovie/${f} ${package_dir}/${f} COPYONLY)
  list(APPEND package_sources ${CMAKE_CURRENT_SOURCE_DIR}/granmovie/${f})
endforeach()
install(TARGETS granmovie_python LIBRARY DESTINATION ${GRANMOVIE_PYTHON_DIR}/granmovie)
install(FILES ${package_sources} DESTINATION ${GRANMOVIE_PYTHON_DIR}/granmovie)

set(GRANMOVIE_PYTHON_MODULE ON PARENT_SCOPE)
set(GRANMOVIE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
