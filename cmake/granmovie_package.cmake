# A Debian package of what `cmake --install` installs, under /usr:
#   cpack --config build/CPackConfig.cmake -G DEB     (tools/package builds and checks it)
# Its Depends are found by dpkg-shlibdeps from the libraries the program and
# libraries link (OSMesa, HDF5, libav including libavfilter, libpng, FreeType, fontconfig, MPI when
# built with it). Recommends: what `granmovie profiles` runs (Python with h5py,
# NumPy and matplotlib), the system's DejaVu Sans (the shipped copy is the
# fallback), and Eigen's headers for find_package(granmovie).
set(CPACK_PACKAGE_NAME granmovie)
set(CPACK_PACKAGE_VENDOR "granmovie")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "event-driven 2D granular gases, off-screen figures and movies")
set(CPACK_PACKAGE_DESCRIPTION "granmovie simulates 2D granular gases (inelastic hard disks of several sizes
in a periodic box, driven by heat-reservoir lines) with an exact event-driven
algorithm, writes each run to an HDF5 file, renders it off screen (OSMesa) into
PNG figures and MP4 movies, and exports trajectories as GSD or extended XYZ.
Includes its libraries, their headers and a CMake package (find_package).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(GRANMOVIE_PACKAGE_CONTACT "granmovie maintainers" CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT ${GRANMOVIE_PACKAGE_CONTACT})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The program's own libraries are in the package: dpkg-shlibdeps finds them here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
# A shlibs file and the ldconfig trigger for the libraries in /usr/lib.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-h5py, python3-numpy, python3-matplotlib, fonts-dejavu-core, libeigen3-dev")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-gsd, cmake")
set(CPACK_GENERATOR DEB)
set(CPACK_SOURCE_GENERATOR "")
include(CPack)
