add_executable(granmovie
  granmovie/main.cpp
  granmovie/run_command.cpp
  granmovie/run_job.cpp
  granmovie/render_command.cpp
  granmovie/compare_command.cpp
  granmovie/comparison_text.cpp
  granmovie/regress_command.cpp
  granmovie/regress_case.cpp
  granmovie/regress_report.cpp
  granmovie/text_output.cpp
  granmovie/figure_command.cpp
  granmovie/movie_command.cpp
  granmovie/profiles_command.cpp
  granmovie/export_command.cpp
  granmovie/analyze_command.cpp
  granmovie/run_files.cpp
  granmovie/sweep_command.cpp
  granmovie/sweep_plan.cpp
  granmovie/local_sweep.cpp
  granmovie/mpi_sweep.cpp
  granmovie/figures.cpp
  granmovie/frame_pipeline.cpp
  granmovie/terminal.cpp)
target_link_libraries(granmovie PRIVATE granmovie::sim granmovie::scene granmovie::io granmovie::render granmovie::analysis granmovie::files CLI11::CLI11 Threads::Threads
  granmovie::warnings)
# Installed, the program finds its libraries relative to itself (bin/../lib),
# so an installed tree can be moved anywhere.
file(RELATIVE_PATH lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(granmovie PROPERTIES INSTALL_RPATH "$ORIGIN/${lib_from_bin}")
# The data files (the font, the plot script) are staged into the build tree
# with the program, which looks for them next to itself.
add_dependencies(granmovie granmovie_data)
install(TARGETS granmovie RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The name the installed package gives the program (granmovie_add_image_regression).
add_executable(granmovie::granmovie ALIAS granmovie)
if(MPI_C_FOUND)
  target_link_libraries(granmovie PRIVATE MPI::MPI_C)
  target_compile_definitions(granmovie PRIVATE GRANMOVIE_HAVE_MPI)
endif()

add_subdirectory(bench)
