# granmovie::frame — the plain Frame value shared by sim and render (no
# dependencies). Its own include folder: render sees this header and no other
# of the simulation's.
add_library(granmovie_frame INTERFACE)
granmovie_public_headers(granmovie_frame INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
granmovie_library(granmovie_frame frame)
