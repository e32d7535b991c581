# Tests of btfcut::previewer and btfcut/quality: samplers against the Synthesizer's ground truth and
# against hand-built grids, analytic scenes, cosine handling, environment convergence, the raster
# file, the executable on the bundled configs, and MSSIM against scikit-image.
btfcut_add_gtest(test_previewer
  SOURCES quality_test.cpp sampler_test.cpp scene_test.cpp raster_file_test.cpp tool_test.cpp codebtf_test.cpp
          compare_test.cpp orientation_test.cpp codebtf_material_test.cpp
  LIBS btfcut::previewer btfcut::synth
  # run only by previewer_mssim_vs_skimage below, which provides the venv
  FILTER "-MssimReference.*")
# The codeBTF and compare tests make their data with the real tools.
add_dependencies(test_previewer previewer compressor synthesizer preprocessor resampler)

# MSSIM against scikit-image (PyPI) in a venv of the build tree. The fixture creates it once; if
# that fails (no network), the dependent test is reported as not run, i.e. failed, never skipped.
set(previewer_venv ${CMAKE_BINARY_DIR}/previewer-skimage-venv)
add_test(NAME previewer_skimage_venv
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup_skimage_venv.sh ${previewer_venv})
set_tests_properties(previewer_skimage_venv PROPERTIES FIXTURES_SETUP previewer_skimage TIMEOUT 600)
add_test(NAME previewer_mssim_vs_skimage
         COMMAND test_previewer --gtest_filter=MssimReference.*)
set_tests_properties(previewer_mssim_vs_skimage PROPERTIES
  FIXTURES_REQUIRED previewer_skimage TIMEOUT 120
  ENVIRONMENT "BTFCUT_SKIMAGE_PYTHON=${previewer_venv}/bin/python;BTFCUT_SKIMAGE_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/mssim_reference.py"
  # a skip would pass silently: demand the comparison lines
  PASS_REGULAR_EXPRESSION "scikit-image -?[0-9]"
  FAIL_REGULAR_EXPRESSION "SKIPPED|FAILED")
