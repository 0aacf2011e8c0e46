# granmovie::frame — the plain Frame value shared by sim and render (no
# dependencies). Its own include folder: render sees this header and no other
# of the simulation's.
add_library(granmovie_frame INTERFACE)
target_include_directories(granmovie_frame INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(granmovie::frame ALIAS granmovie_frame)
