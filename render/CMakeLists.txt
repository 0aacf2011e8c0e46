find_package(PkgConfig REQUIRED)
# OSMesa alone (never also libGL: every GL call would become a no-op).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Fontconfig REQUIRED)
find_package(ZLIB REQUIRED)
# libdeflate for its Adler-32 only (SIMD; zlib's took 0.9 ms of a 1024^2 PNG).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavfilter libavutil libswscale)

# granmovie::render — Frame values to images, PNG files, comparisons, text.
add_library(granmovie_render SHARED
  src/colormap_tables.cpp
  src/disk_instances.cpp
  src/disk_values.cpp
  src/frame_history.cpp
  src/look.cpp
  src/page.cpp
  src/profiles.cpp
  src/gl.cpp
  src/grid_pass.cpp
  src/image.cpp
  src/osmesa_context.cpp
  src/renderer.cpp
  src/overlay.cpp
  src/rgb.cpp
  src/shaders.cpp
  src/png_file.cpp
  src/image_compare.cpp
  src/antialiased_pixel.cpp
  src/structural_similarity.cpp
  src/text.cpp
  src/data_files.cpp
  src/movie_encoder.cpp
  src/movie_reader.cpp)
granmovie_public_headers(granmovie_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_render
  PUBLIC granmovie::frame
  PRIVATE granmovie::analysis granmovie::files PkgConfig::OSMESA PkgConfig::LIBAV PNG::PNG ZLIB::ZLIB PkgConfig::LIBDEFLATE Freetype::Freetype Fontconfig::Fontconfig
          Threads::Threads ${CMAKE_DL_LIBS} granmovie::warnings)
# Where the data files are, relative to the program's folder and to this
# library's (the same in the build tree and in an installed tree): relative
# paths only, so an installed tree can be moved.
file(RELATIVE_PATH data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${GRANMOVIE_DATA_SUBDIR})
file(RELATIVE_PATH data_from_lib ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_PREFIX}/${GRANMOVIE_DATA_SUBDIR})
set_source_files_properties(src/data_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRANMOVIE_DATA_FROM_BIN=\"${data_from_bin}\";GRANMOVIE_DATA_FROM_LIB=\"${data_from_lib}\"")
target_compile_definitions(granmovie_render PRIVATE GL_GLEXT_PROTOTYPES)
granmovie_library(granmovie_render render)
