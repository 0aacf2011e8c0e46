# Unit and validation tests (default: fast enough for every CI run), and long
# validations under the label "long" (tools/test --long). Tests that write
# files make a unique temporary folder each (support/temp_dir.hpp, in_temp_dir.sh).
set(in_temp_dir ${CMAKE_CURRENT_SOURCE_DIR}/support/in_temp_dir.sh)
granmovie_add_test(test_sim
  SOURCES sim/test_collision.cpp sim/test_event_queue.cpp sim/test_thermostat.cpp sim/test_simulation.cpp
          sim/test_checkpoint.cpp
  LIBS granmovie::sim)
# Walls and gravity in whole simulations, and (white-box) their contact times
# and collision rules alone.
granmovie_add_test(test_walls SOURCES sim/test_walls.cpp sim/test_wall_rules.cpp sim/test_initial_states.cpp LIBS granmovie::sim)
target_include_directories(test_walls PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
# White-box: the vector kernel of the predictions, against contact_time.
granmovie_add_test(test_contact_times SOURCES sim/test_contact_times.cpp LIBS granmovie::sim)
target_include_directories(test_contact_times PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
granmovie_add_test(test_sim_validation
  SOURCES sim/test_elastic.cpp sim/test_cooling.cpp sim/test_extremes.cpp sim/test_renumber.cpp
  LIBS granmovie::sim LABELS validation)
# The look-ahead prefetch pipeline changes no bit at any depth.
granmovie_add_test(test_look_ahead SOURCES sim/test_look_ahead.cpp LIBS granmovie::sim)
granmovie_add_test(test_sim_long SOURCES sim/test_long.cpp LIBS granmovie::sim LABELS long)
# Radius distributions: the drawn radii against their laws, simulations of
# spread disks, scenes without a spread as before, the refusals.
granmovie_add_test(test_sizes SOURCES sim/test_radius_distribution.cpp LIBS granmovie::scene granmovie::sim)
target_compile_definitions(test_sizes PRIVATE GRANMOVIE_SCENES="${PROJECT_SOURCE_DIR}/assets/scenes")
# Rough disks that spin: the collision rule alone, and whole gases against theory.
granmovie_add_test(test_rough SOURCES sim/test_rough_collision.cpp sim/test_rough_gas.cpp sim/test_smooth_regression.cpp
  LIBS granmovie::sim)
granmovie_add_test(test_files SOURCES files/test_output_files.cpp LIBS granmovie::files)
granmovie_add_test(test_scene SOURCES scene/test_scene_file.cpp scene/test_text_file.cpp scene/test_walls_keys.cpp
  scene/test_initial_keys.cpp scene/test_rotation_keys.cpp scene/test_look_overrides.cpp LIBS granmovie::scene)
granmovie_add_test(test_io SOURCES io/test_run_file.cpp io/test_run_file_status.cpp io/test_trajectory.cpp
  io/test_walls_run_file.cpp
  LIBS granmovie::io granmovie::scene HDF5::HDF5)

add_test(NAME cli.run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run PROPERTIES LABELS cli TIMEOUT 300)

add_test(NAME cli.reliability COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/reliability_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.reliability PROPERTIES LABELS cli TIMEOUT 300)

# Outputs never destroy inputs or other files (same file by device and inode,
# links planted at temporary names, special files, two outputs of one name);
# values that cannot work refused before the run; messages that say what happened.
add_test(NAME cli.safe_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/safe_outputs_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.safe_outputs PROPERTIES LABELS cli TIMEOUT 300)

# --version, help COMMAND, misspelt commands and usage errors; every option of
# every subcommand's --help documented in docs/cli.md (and no stale rows).
add_test(NAME cli.conventions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_conventions.py $<TARGET_FILE:granmovie> ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(cli.conventions PROPERTIES LABELS cli TIMEOUT 120)

# granmovie export: GSD read back with gsd.hoomd (python3-gsd), extended XYZ with a parser of its own.
# Radius spreads: refusals (exit 2, file:line:key), drawn radii and masses in
# the run file, exported, drawn, resumed.
add_test(NAME cli.sizes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sizes_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.sizes PROPERTIES LABELS cli TIMEOUT 300)

add_test(NAME cli.export COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.export PROPERTIES LABELS cli TIMEOUT 300)

# cmake --install into a fresh prefix, moved elsewhere: the installed program
# alone (source and build trees hidden when run as root), and
# examples/image-regression built against it through find_package(granmovie).
add_test(NAME install.relocatable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.relocatable PROPERTIES LABELS install TIMEOUT 300
  ENVIRONMENT "CMAKE=${CMAKE_COMMAND};CTEST=${CMAKE_CTEST_COMMAND}")

# The Debian package built from this tree, its file list checked, installed with
# apt-get, used from a folder of its own and removed (root only: skipped
# otherwise). Label long: it changes the machine's /usr while it runs.
add_test(NAME package.deb
  COMMAND ${in_temp_dir} ${PROJECT_SOURCE_DIR}/tools/package --build ${PROJECT_BINARY_DIR} -o @TMP@ --install-check)
set_tests_properties(package.deb PROPERTIES LABELS "package;long" TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# --resume, failures left visible, signals while a scene never comes, a sweep of 10^6 runs.
add_test(NAME cli.recovery COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/recovery_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.recovery PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.sweep_rough COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_rough_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.sweep PROPERTIES LABELS cli TIMEOUT 600)
set_tests_properties(cli.sweep_rough PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.slurm_scripts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_scripts_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.slurm_scripts PROPERTIES LABELS cli TIMEOUT 300)

granmovie_add_test(test_render
  SOURCES render/test_renderer.cpp render/test_compare.cpp render/test_movie.cpp render/test_instances.cpp render/test_looks.cpp render/test_rough_render.cpp
          render/test_panel_units.cpp
  LIBS granmovie::render granmovie::sim granmovie::scene granmovie::io)
# The renderer's CPU half (render/src/disk_instances.hpp) is tested alone, without GL.
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
add_test(NAME cli.render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.render PROPERTIES LABELS cli TIMEOUT 300)
granmovie_add_test(test_movie_cli SOURCES cli/test_movie_cli.cpp LIBS granmovie::render LABELS cli)
target_compile_definitions(test_movie_cli PRIVATE GRANMOVIE_BIN="$<TARGET_FILE:granmovie>")
add_dependencies(test_movie_cli granmovie)
granmovie_add_test(test_checkpoint_cli SOURCES cli/test_checkpoint_cli.cpp LIBS granmovie::render granmovie::io LABELS cli)
target_compile_definitions(test_checkpoint_cli PRIVATE GRANMOVIE_BIN="$<TARGET_FILE:granmovie>")
add_dependencies(test_checkpoint_cli granmovie)

# The paper's claims on shortened fixed-seed runs (draft quality, about 20 s on
# 2 cores), and the full paper-quality reproduction (label "long").
add_test(NAME paper.claims_draft
  COMMAND ${in_temp_dir} ${CMAKE_COMMAND} -E env GRANMOVIE_BIN=$<TARGET_FILE:granmovie>
          ${PROJECT_SOURCE_DIR}/tools/reproduce-paper --quality draft -o @TMP@/paper-draft
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(paper.claims_draft PROPERTIES LABELS "paper" TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME paper.reproduce_full
  COMMAND ${in_temp_dir} ${CMAKE_COMMAND} -E env GRANMOVIE_BIN=$<TARGET_FILE:granmovie>
          ${PROJECT_SOURCE_DIR}/tools/reproduce-paper --quality paper -o @TMP@/paper
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(paper.reproduce_full PROPERTIES LABELS "paper;long" TIMEOUT 1800 RUN_SERIAL TRUE)

# The trade-off report (tools/bench/tradeoffs): shortened runs in the default
# suite (about 70 s: the script and every run it makes still work; its numbers
# are not measurements), the measured report under "long".
add_test(NAME bench.tradeoffs_quick
  COMMAND ${in_temp_dir} ${CMAKE_COMMAND} -E env GRANMOVIE_BIN_DIR=$<TARGET_FILE_DIR:granmovie>
          ${PROJECT_SOURCE_DIR}/tools/bench/tradeoffs --quick -o @TMP@/tradeoffs-quick
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(bench.tradeoffs_quick PROPERTIES LABELS "bench" TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME bench.tradeoffs
  COMMAND ${in_temp_dir} ${CMAKE_COMMAND} -E env GRANMOVIE_BIN_DIR=$<TARGET_FILE_DIR:granmovie>
          ${PROJECT_SOURCE_DIR}/tools/bench/tradeoffs -o @TMP@/tradeoffs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(bench.tradeoffs PROPERTIES LABELS "bench;long" TIMEOUT 3600 RUN_SERIAL TRUE)

# The Python module (python/), when it is built.
if(GRANMOVIE_PYTHON_MODULE)
  add_subdirectory(${PROJECT_SOURCE_DIR}/python/tests ${PROJECT_BINARY_DIR}/python/tests)
endif()
# Rough against smooth disks in the paper's segregation scene: a sweep of
# seeds and the claim tools/rough/claims.py measures on it (label long).
add_test(NAME rough.segregation_claim
  COMMAND ${in_temp_dir} ${CMAKE_CURRENT_SOURCE_DIR}/cli/rough_claims.sh $<TARGET_FILE:granmovie> ${PROJECT_SOURCE_DIR} @TMP@)
set_tests_properties(rough.segregation_claim PROPERTIES LABELS "cli;long" TIMEOUT 1800)
# granmovie::analysis: g(r) of ideal gases and of elastic disks (Henderson),
# clusters of hand-made frames, the MSD of free flight, velocity moments, the
# paper's measures; and the renderer's clusters against analysis::find_clusters.
granmovie_add_test(test_analysis SOURCES analysis/test_analysis.cpp analysis/test_cluster_rule.cpp
  LIBS granmovie::analysis granmovie::sim granmovie::render)
target_include_directories(test_analysis PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
# granmovie analyze: its datasets against the run file, its measures against tools/paper/claims.py.
add_test(NAME cli.analyze COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/analyze_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.analyze PROPERTIES LABELS cli TIMEOUT 300)
# Progress lines in a log file (stdout not a terminal): run and sweep, --progress-every.
add_test(NAME cli.progress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.progress PROPERTIES LABELS cli TIMEOUT 300)
# granmovie regress and compare's tolerances end to end (docs/image-regression.md);
# SSIM against scikit-image's structural_similarity with the same parameters.
add_test(NAME cli.regress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/regress_cli.sh $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.regress PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.ssim_reference COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_ssim.py $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.ssim_reference PROPERTIES LABELS cli TIMEOUT 120)
# The HTML report in headless Chromium: it loads, shows every image, has no
# console errors, and its slider and flip work (skipped without Chromium).
add_test(NAME cli.regress_report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report.py $<TARGET_FILE_DIR:granmovie> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.regress_report PROPERTIES LABELS "cli;browser" TIMEOUT 180 SKIP_RETURN_CODE 77)
# The project's goldens of scene frames through its own suite and granmovie
# regress, as a project that draws with granmovie would check them
# (tests/regress/suite.toml; docs/testing.md says how to update them).
granmovie_add_image_regression(render.goldens_suite ${CMAKE_CURRENT_SOURCE_DIR}/regress/suite.toml -j 2)
