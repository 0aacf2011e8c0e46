# granmovie::files — how every output file is written (the run, the sweep, PNG
# images, movies, trajectories, tables): never over an input or another
# output, never into a special file, never through a name planted at a
# temporary name. Linked by io, render and the program; links nothing.
add_library(granmovie_files SHARED src/output_files.cpp)
granmovie_public_headers(granmovie_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_files PRIVATE granmovie::warnings)
granmovie_library(granmovie_files files)
