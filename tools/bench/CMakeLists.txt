# Benchmarks print numbers; they are never tests.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE granmovie::sim granmovie::scene granmovie::warnings)
