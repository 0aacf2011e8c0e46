# granmovie::analysis — measurements over frames, as arrays: the radial
# distribution function, clusters, the mean squared displacement, velocity
# distributions and the paper's measures (docs/analysis.md). Sees only Frame
# (granmovie::frame): no files, no pictures, no simulation. The renderer's
# colouring by cluster uses its contact rule (contact_rule.hpp).
add_library(granmovie_analysis SHARED src/box_geometry.cpp src/rdf.cpp src/clusters.cpp src/msd.cpp src/velocities.cpp
  src/measures.cpp)
granmovie_public_headers(granmovie_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granmovie_analysis PUBLIC granmovie::frame PRIVATE granmovie::warnings)
granmovie_library(granmovie_analysis analysis)
