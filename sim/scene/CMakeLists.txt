# granmovie::scene — scene files (TOML) to validated values: physics for sim, a
# style for render, and the output settings.
add_library(granmovie_scene src/scene_file.cpp src/sweep_file.cpp src/toml_reader.cpp)
target_include_directories(granmovie_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_scene PUBLIC granmovie::sim granmovie::render PRIVATE tomlplusplus::tomlplusplus granmovie::warnings)
add_library(granmovie::scene ALIAS granmovie_scene)
