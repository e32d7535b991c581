# The accuracy-vs-time study (scripts/study/run-study.sh, docs/accuracy-vs-time.md): its ground-truth
# helper, and the quick mode as a test (tiny materials, every knob, CSV and plots checked).
if(NOT "Synthesizer" IN_LIST BTFCUT_SKIP_COMPONENTS)
  # Decoded onionBTF/codeBTF values against the Synthesizer's analytic model on the onion grid.
  add_executable(study_truth_rmse truth_rmse.cpp)
  target_link_libraries(study_truth_rmse PRIVATE btfcut::tools btfcut::synth btfcut_warnings)
  set_target_properties(study_truth_rmse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})

  # matplotlib (PyPI) in a venv of the build tree, made once by a fixture so that the study's own
  # time limit measures the study; without network the dependent test is not run, i.e. fails.
  set(study_venv ${CMAKE_BINARY_DIR}/study-venv)
  add_test(NAME study_venv COMMAND ${CMAKE_SOURCE_DIR}/scripts/study/setup-venv.sh ${study_venv})
  set_tests_properties(study_venv PROPERTIES FIXTURES_SETUP study_venv TIMEOUT 600)
  # Quick mode: synthesize, resample, compress, compare, bench every sweep point, then
  # scripts/study/check.py asserts the CSV is complete and finite, the plots exist and sizes and
  # qualities behave (stricter thresholds never smaller, ratios and MSSIM in plausible ranges).
  # About 40 s of CPU (100-200 s wall on this shared 2-core machine); the timeout leaves room for load.
  add_test(NAME study_quick
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/study/run-study.sh --quick ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/test-tmp/study-quick)
  set_tests_properties(study_quick PROPERTIES
    FIXTURES_REQUIRED study_venv TIMEOUT 900
    ENVIRONMENT "BTFCUT_STUDY_VENV=${study_venv};POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache"
    PASS_REGULAR_EXPRESSION "study check: passed"
    FAIL_REGULAR_EXPRESSION "study check: FAILED")

  # The transform-coding prototype (scripts/study/transform_coding.py) on an 8 x 8 material: its
  # emulated PCA against the real pca_baseline, a saved onionBTF through the C++ reader, the step as
  # a rate knob. A few seconds.
  add_test(NAME study_transform_coding
           COMMAND ${study_venv}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/transform_coding_check.py ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/test-tmp/study-transform-coding)
  set_tests_properties(study_transform_coding PROPERTIES
    FIXTURES_REQUIRED study_venv TIMEOUT 300
    ENVIRONMENT "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;BTFCUT_DATA_DIR=${CMAKE_SOURCE_DIR}/data"
    PASS_REGULAR_EXPRESSION "transform coding check: passed"
    FAIL_REGULAR_EXPRESSION "transform coding check: FAILED")

  # The rate-distortion mode (scripts/study/run-rd.sh) on an 8 x 8 stone with MLVQ, the factor codec
  # and the PCA: every row complete and finite, plots and summary written. About a minute.
  add_test(NAME study_rd
           COMMAND ${study_venv}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/rd_check.py ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/test-tmp/study-rd)
  set_tests_properties(study_rd PROPERTIES
    FIXTURES_REQUIRED study_venv TIMEOUT 600
    ENVIRONMENT "BTFCUT_STUDY_VENV=${study_venv};POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;BTFCUT_DATA_DIR=${CMAKE_SOURCE_DIR}/data"
    PASS_REGULAR_EXPRESSION "rd check: passed"
    FAIL_REGULAR_EXPRESSION "rd check: FAILED")
endif()
