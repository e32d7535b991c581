# Tests of components/RasterizerOpenGL: the OBJ reader (strict, file:line errors) and the OpenGL
# rasterizer against the Previewer's analytic ray caster. OpenGL needs an X display, so the whole
# binary runs as one ctest under `xvfb-run -a` (Mesa's llvmpipe), display or not.
if(NOT TARGET btfcut::rasterizer_gl)
  return()
endif()
find_program(BTFCUT_XVFB_RUN xvfb-run)

add_executable(test_rasterizer_gl obj_test.cpp rasterizer_gl_test.cpp)
target_link_libraries(test_rasterizer_gl PRIVATE btfcut::rasterizer_gl btfcut::previewer btfcut_test_main btfcut_warnings)
target_include_directories(test_rasterizer_gl PRIVATE ${CMAKE_SOURCE_DIR}/tests)
set_target_properties(test_rasterizer_gl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

if(BTFCUT_XVFB_RUN)
  # -a: a free display number, so parallel ctest jobs never share a server.
  add_test(NAME rasterizer_gl COMMAND ${BTFCUT_XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset" $<TARGET_FILE:test_rasterizer_gl>)
else()
  # Not a skip: a missing Xvfb must show up as a failure (scripts/install-deps.sh installs it).
  add_test(NAME rasterizer_gl COMMAND ${CMAKE_COMMAND} -E echo "xvfb-run not found: run scripts/install-deps.sh")
  set_tests_properties(rasterizer_gl PROPERTIES WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "^never$")
endif()
set_tests_properties(rasterizer_gl PROPERTIES TIMEOUT 120 ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1"
                     FAIL_REGULAR_EXPRESSION "FAILED|SKIPPED")
