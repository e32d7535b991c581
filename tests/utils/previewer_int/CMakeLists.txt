# Tests of previewer_int: the window under Xvfb (Mesa llvmpipe) renders frames, and its screenshot
# matches the offline previewer's image of the same view. One ctest under `xvfb-run -a`.
if(NOT TARGET btfcut::previewer_int)
  return()
endif()
find_program(BTFCUT_XVFB_RUN xvfb-run)

add_executable(test_previewer_int previewer_int_test.cpp)
target_link_libraries(test_previewer_int PRIVATE btfcut::previewer_int btfcut::synth btfcut_test_main btfcut_warnings)
target_include_directories(test_previewer_int PRIVATE ${CMAKE_SOURCE_DIR}/tests)
set_target_properties(test_previewer_int PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(test_previewer_int previewer_int previewer)
# The bundled codeBTF config runs on the Evaluator's golden file.
target_compile_definitions(test_previewer_int PRIVATE
  BTFCUT_EVALUATOR_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/components/evaluator/golden")

if(BTFCUT_XVFB_RUN)
  add_test(NAME previewer_int COMMAND ${BTFCUT_XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset" $<TARGET_FILE:test_previewer_int>)
else()
  add_test(NAME previewer_int COMMAND ${CMAKE_COMMAND} -E echo "xvfb-run not found: run scripts/install-deps.sh")
  set_tests_properties(previewer_int PROPERTIES PASS_REGULAR_EXPRESSION "^never$")
endif()
set_tests_properties(previewer_int PROPERTIES TIMEOUT 180 ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1"
                     FAIL_REGULAR_EXPRESSION "FAILED|SKIPPED")
