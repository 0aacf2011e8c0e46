add_executable(granmovie
  granmovie/main.cpp
  granmovie/run_command.cpp
  granmovie/terminal.cpp)
target_link_libraries(granmovie PRIVATE granmovie::sim granmovie::scene granmovie::io CLI11::CLI11 granmovie::warnings)

add_subdirectory(bench)
