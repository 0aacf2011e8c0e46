# The data files the program reads at run time, installed to share/granmovie/
# and copied to the same place in the build tree (build/share/granmovie/), so
# that the program finds them next to itself in both (render/src/data_files.cpp)
# and no path of the source tree is compiled in. Layout (docs/install.md):
#   fonts/    DejaVu Sans and its licence (when fontconfig has no DejaVu Sans)
#   python/   the profile plot of `granmovie profiles` and the run-file reader it imports
#   scenes/   the paper's, the movies' and the walls' scenes
#   sweeps/   the Slurm job scripts

add_custom_target(granmovie_data ALL)

# granmovie_data(DESTINATION SUBDIR [FILES file...] [PROGRAMS file...])
function(granmovie_data)
  cmake_parse_arguments(ARG "" "DESTINATION" "FILES;PROGRAMS" ${ARGN})
  set(outputs)
  foreach(file IN LISTS ARG_FILES ARG_PROGRAMS)
    cmake_path(GET file FILENAME name)
    set(out ${PROJECT_BINARY_DIR}/${GRANMOVIE_DATA_SUBDIR}/${ARG_DESTINATION}/${name})
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${out}
      DEPENDS ${file} VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  string(MAKE_C_IDENTIFIER "granmovie_data_${ARG_DESTINATION}" step)
  add_custom_target(${step} DEPENDS ${outputs})
  add_dependencies(granmovie_data ${step})
  if(ARG_FILES)
    install(FILES ${ARG_FILES} DESTINATION ${GRANMOVIE_DATA_SUBDIR}/${ARG_DESTINATION})
  endif()
  if(ARG_PROGRAMS)
    install(PROGRAMS ${ARG_PROGRAMS} DESTINATION ${GRANMOVIE_DATA_SUBDIR}/${ARG_DESTINATION})
  endif()
endfunction()

set(src ${PROJECT_SOURCE_DIR})
granmovie_data(DESTINATION fonts FILES ${src}/assets/fonts/DejaVuSans.ttf ${src}/assets/fonts/LICENSE-DejaVu.txt)
granmovie_data(DESTINATION python PROGRAMS ${src}/tools/paper/plot_profiles.py FILES ${src}/tools/paper/runfile.py)
file(GLOB paper_scenes CONFIGURE_DEPENDS ${src}/assets/scenes/paper/*.toml)
granmovie_data(DESTINATION scenes/paper FILES ${paper_scenes})
file(GLOB movie_scenes CONFIGURE_DEPENDS ${src}/assets/scenes/movies/*.toml)
granmovie_data(DESTINATION scenes/movies FILES ${movie_scenes})
file(GLOB wall_scenes CONFIGURE_DEPENDS ${src}/assets/scenes/walls/*.toml)
granmovie_data(DESTINATION scenes/walls FILES ${wall_scenes})
file(GLOB job_scripts CONFIGURE_DEPENDS ${src}/assets/sweeps/*.sh)
granmovie_data(DESTINATION sweeps PROGRAMS ${job_scripts})
unset(src)
