# Benchmarks print numbers; they are never tests.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE granmovie::sim granmovie::warnings)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE granmovie::render granmovie::sim granmovie::temp_dir granmovie::warnings)
# --values times the renderer's CPU half (render/src/disk_values.hpp) alone; --order z
# numbers the disks as the simulation does (sim/src/spatial_order.hpp).
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/render/src ${PROJECT_SOURCE_DIR}/sim/src)
add_executable(bench_movie bench_movie.cpp)
target_link_libraries(bench_movie PRIVATE granmovie::render granmovie::sim granmovie::scene granmovie::io Threads::Threads granmovie::temp_dir granmovie::warnings)
add_executable(bench_tradeoffs_render bench_tradeoffs_render.cpp)
target_link_libraries(bench_tradeoffs_render PRIVATE granmovie::render granmovie::io granmovie::temp_dir granmovie::warnings)
add_executable(bench_checkpoint bench_checkpoint.cpp)
target_link_libraries(bench_checkpoint PRIVATE granmovie::sim granmovie::scene granmovie::io granmovie::temp_dir granmovie::warnings)
# The paper's scenes, read from the source tree wherever the benchmark is started.
foreach(bench bench_movie bench_checkpoint)
  target_compile_definitions(${bench} PRIVATE GRANMOVIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_executable(bench_analysis bench_analysis.cpp)
target_link_libraries(bench_analysis PRIVATE granmovie::analysis granmovie::render granmovie::warnings)
