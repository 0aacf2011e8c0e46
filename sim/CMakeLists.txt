add_subdirectory(frame)

# granmovie::sim — the event-driven core. Links Eigen only.
add_library(granmovie_sim SHARED
  src/cell_grid.cpp
  src/checkpoint.cpp
  src/collapse_detector.cpp
  src/contact_times.cpp
  src/event_queue.cpp
  src/initial_state.cpp
  src/profile_accumulator.cpp
  src/reservoir_lines.cpp
  src/radius_distribution.cpp
  src/scene.cpp
  src/series_recorder.cpp
  src/event_loop.cpp
  src/event_loop_rough.cpp
  src/event_loop_state.cpp
  src/walls.cpp
  src/wall_contact_root.cpp
  src/renumber.cpp
  src/simulation.cpp)
granmovie_public_headers(granmovie_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_sim PUBLIC granmovie::frame Eigen3::Eigen PRIVATE granmovie::warnings)
# No fused multiply-adds, even in a build for a newer processor (-march):
# contact_times' vector lanes and contact_time must round alike, and a run's
# bits should not depend on the flags it was built with.
target_compile_options(granmovie_sim PRIVATE -ffp-contract=off)
granmovie_library(granmovie_sim sim)

add_subdirectory(io)
