# granmovie::scene — scene files (TOML) to validated values: physics for sim, a
# style for render, and the output settings.
add_library(granmovie_scene SHARED src/scene_file.cpp src/scene_looks.cpp src/scene_checks.cpp src/scene_overrides.cpp
  src/scene_walls.cpp src/scene_initial.cpp src/scene_sizes.cpp src/scene_rotation.cpp src/sweep_file.cpp src/suite_file.cpp src/look_overrides.cpp src/sweep_warnings.cpp src/text_file.cpp src/toml_reader.cpp)
granmovie_public_headers(granmovie_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_scene PUBLIC granmovie::sim granmovie::render PRIVATE tomlplusplus::tomlplusplus granmovie::warnings)
granmovie_library(granmovie_scene scene)
