# cmake --install build --prefix P: the program, its data files
# (cmake/granmovie_data.cmake), the libraries with their public headers, and a
# CMake package, so that another project can
#   find_package(granmovie REQUIRED)
#   target_link_libraries(app PRIVATE granmovie::render)
# (docs/install.md; examples/image-regression/ is such a project).
include(CMakePackageConfigHelpers)

get_property(libraries GLOBAL PROPERTY GRANMOVIE_LIBRARIES)
install(TARGETS ${libraries} EXPORT granmovieTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Every header of an include/ folder is public (private headers live in src/);
# each folder holds granmovie/..., so they merge into one include/granmovie/.
get_property(include_dirs GLOBAL PROPERTY GRANMOVIE_INCLUDE_DIRS)
foreach(dir IN LISTS include_dirs)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
endforeach()

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/granmovie)
install(EXPORT granmovieTargets NAMESPACE granmovie:: DESTINATION ${package_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/granmovieConfig.cmake.in
  ${PROJECT_BINARY_DIR}/granmovieConfig.cmake INSTALL_DESTINATION ${package_dir} PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a minor release may change the API, so only the same minor version matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/granmovieConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/granmovieConfig.cmake ${PROJECT_BINARY_DIR}/granmovieConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/granmovie_image_regression.cmake DESTINATION ${package_dir})
