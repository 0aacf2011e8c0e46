# The Python module's tests: pytest with Debian's Python (python3-pytest),
# one ctest test per file so that ctest -j runs them side by side and -R
# picks one. Each gets a fresh --basetemp (in_temp_dir.sh): two pytest runs
# never share, or clean up, each other's folders.
# GRANMOVIE_FUZZ_CORPUS: the corpus tools/fuzz grew (build-fuzz/corpus), read as
# well as the committed seeds when there is one.
set(python_tests scene simulation signals run_file images api examples)
foreach(name IN LISTS python_tests)
  add_test(NAME python.${name}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/support/in_temp_dir.sh ${GRANMOVIE_PYTHON_EXECUTABLE} -m pytest -q
            -p no:cacheprovider --basetemp=@TMP@/pytest ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRANMOVIE_BIN=$<TARGET_FILE:granmovie>;GRANMOVIE_SOURCE=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;GRANMOVIE_FUZZ_CORPUS=${PROJECT_SOURCE_DIR}/build-fuzz/corpus")
endforeach()
