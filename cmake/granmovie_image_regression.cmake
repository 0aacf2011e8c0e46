# granmovie_add_image_regression(NAME SUITE [ARGS...])
#
# Adds the ctest NAME that runs `granmovie regress SUITE` (docs/image-regression.md):
# it passes when every case of the suite matches one of its goldens, and fails
# when a case differs, has no golden yet, or cannot be drawn. SUITE is relative
# to the calling CMakeLists.txt's folder. The test writes into the build tree,
# never beside the suite: the runs of scene cases (NAME-cache/, kept between
# runs), the HTML report (NAME-report/index.html) and the JUnit file
# (NAME.junit.xml) for CI. ARGS go to granmovie regress as they are (-j 2, say).
#
# To accept the images drawn now as goldens (a deliberate act):
#   granmovie regress SUITE --update
#
# The program is the imported target granmovie::granmovie: the installed
# package's (find_package(granmovie)), or, in granmovie's own build, the one
# being built.
function(granmovie_add_image_regression name suite)
  if(NOT TARGET granmovie::granmovie)
    message(FATAL_ERROR "granmovie_add_image_regression: no target granmovie::granmovie (find_package(granmovie) first)")
  endif()
  get_filename_component(suite_path "${suite}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set(out "${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME ${name}
    COMMAND $<TARGET_FILE:granmovie::granmovie> regress "${suite_path}"
            --cache "${out}/${name}-cache" --report "${out}/${name}-report" --junit "${out}/${name}.junit.xml" ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS image-regression)
endfunction()
