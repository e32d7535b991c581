# tests/python: the Python package (python/) and the Mitsuba 3 plugin, run in the venv that
# scripts/mitsuba/setup-venv.sh makes from pinned PyPI versions (fixture mitsuba_venv, label
# mitsuba). evaluate_reference is the C++ API side the package is compared with.
add_executable(evaluate_reference evaluate_reference.cpp)
target_link_libraries(evaluate_reference PRIVATE btfcut::Evaluator btfcut_warnings)
set_target_properties(evaluate_reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(mitsuba_venv ${CMAKE_BINARY_DIR}/mitsuba-venv)
add_test(NAME mitsuba_venv COMMAND ${CMAKE_SOURCE_DIR}/scripts/mitsuba/setup-venv.sh ${mitsuba_venv})
set_tests_properties(mitsuba_venv PROPERTIES FIXTURES_SETUP mitsuba_venv TIMEOUT 900 LABELS mitsuba)

# Dr.Jit's LLVM backend (llvm_ad_rgb) needs LLVM 19 (scripts/install-deps.sh: libllvm19).
find_file(BTFCUT_LIBLLVM19 NAMES libLLVM.so.19.1 libLLVM-19.so
          PATHS /usr/lib/x86_64-linux-gnu /usr/lib/llvm-19/lib NO_DEFAULT_PATH)
if(NOT BTFCUT_LIBLLVM19)
  message(WARNING "libLLVM 19 not found: the llvm_ad_rgb tests will fail; run scripts/install-deps.sh (libllvm19)")
endif()
set(python_test_env
  "BTFCUT_EVALUATOR_LIBRARY=$<TARGET_FILE:btfcut_evaluator>"
  "BTFCUT_EVALUATE_REFERENCE=$<TARGET_FILE:evaluate_reference>"
  "BTFCUT_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "BTFCUT_DATA_DIR=${BTFCUT_DATA_DIR}"
  "BTFCUT_GOLDEN_DIR=${CMAKE_SOURCE_DIR}/tests/components/evaluator/golden"
  "BTFCUT_TEMP_DIR=${CMAKE_BINARY_DIR}/test-tmp"
  "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache"
  "DRJIT_LIBLLVM_PATH=${BTFCUT_LIBLLVM19}")
# A Sanitize tree: python3 is not sanitized, so it preloads the sanitizer runtime our library needs;
# leak checking is off (the interpreter's own allocations at exit; our code's leaks are the C++
# tests' to find), undefined behaviour still stops the process.
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  list(APPEND python_test_env "LD_PRELOAD=${BTFCUT_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0:${BTFCUT_ASAN_OPTIONS}"
       "UBSAN_OPTIONS=${BTFCUT_UBSAN_OPTIONS}")
endif()
foreach(name python_material mitsuba_plane mitsuba_chi2 mitsuba_render_example)
  add_test(NAME ${name} COMMAND ${mitsuba_venv}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED mitsuba_venv TIMEOUT 300 LABELS mitsuba
                       ENVIRONMENT "${python_test_env}")
endforeach()
