# granmovie::io — the HDF5 run file (writer and reader), and trajectories for
# other programs (GSD, extended XYZ).
add_library(granmovie_io SHARED src/hdf5_file.cpp src/hdf5_handle.cpp src/run_writer.cpp src/run_reader.cpp src/run_file_status.cpp
  src/run_state.cpp src/sweep_merge.cpp src/sweep_reader.cpp src/checkpoint_file.cpp src/analysis_file.cpp
  src/trajectory_writer.cpp src/gsd_writer.cpp src/xyz_writer.cpp)
granmovie_public_headers(granmovie_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_io PUBLIC granmovie::sim granmovie::scene granmovie::analysis PRIVATE HDF5::HDF5 granmovie::files granmovie::warnings)
target_compile_definitions(granmovie_io PRIVATE GRANMOVIE_VERSION="${PROJECT_VERSION}")
granmovie_library(granmovie_io io)
