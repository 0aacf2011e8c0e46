find_package(PkgConfig REQUIRED)
# OSMesa alone (never also libGL: every GL call would become a no-op).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavfilter libavutil libswscale)

# granmovie::render — Frame values to images, PNG files, comparisons, text.
add_library(granmovie_render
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
  src/text.cpp
  src/movie_encoder.cpp
  src/movie_reader.cpp)
target_include_directories(granmovie_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_render
  PUBLIC granmovie::frame
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PNG::PNG ZLIB::ZLIB Freetype::Freetype Threads::Threads granmovie::warnings)
target_compile_definitions(granmovie_render PRIVATE GL_GLEXT_PROTOTYPES GRANMOVIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_library(granmovie::render ALIAS granmovie_render)
