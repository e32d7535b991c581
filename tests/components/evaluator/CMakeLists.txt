# tests/components/evaluator: the Evaluator on codeBTFs made by the real compressor (tests may
# link btfcut::compressor; the library may not), frozen golden files, truncation/corruption loops,
# importance sampling, and an outside project built against an install of the package.
btfcut_add_gtest(test_evaluator
  # axis_taps_batch.cpp: an internal of the library (hidden there), compiled in to be tested alone
  SOURCES fixtures.cpp ${CMAKE_SOURCE_DIR}/components/Evaluator/src/axis_taps_batch.cpp
          ${CMAKE_SOURCE_DIR}/tests/core/compressor/test_data.cpp ${CMAKE_SOURCE_DIR}/tests/core/compressor/rotated_onion.cpp
          modifiers_test.cpp evaluator_test.cpp
          golden_test.cpp sampling_test.cpp fast_math_test.cpp batch_decoder_test.cpp reference_decoder_test.cpp materials_test.cpp concurrent_load_test.cpp
          factor_material_test.cpp
  LIBS btfcut::Evaluator btfcut::compressor
  # Golden.Regenerate rewrites golden/ and is run by hand only (see golden_test.cpp)
  FILTER "-Golden.Regenerate")
target_compile_definitions(test_evaluator PRIVATE
  BTFCUT_EVALUATOR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
target_include_directories(test_evaluator PRIVATE ${CMAKE_SOURCE_DIR}/tests/core/compressor
                                                  ${CMAKE_SOURCE_DIR}/components/Evaluator/src)

# find_package(btfcut) from outside: install the evaluator component into the build tree, then
# configure, build and run examples/ against that prefix. In a Sanitize tree the outside project is
# compiled and linked with the same compiler and sanitizers (a sanitized library needs their runtime).
set(example_sanitize_flags)
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set(example_sanitize_flags "-DSANITIZE_FLAGS=${CMAKE_CXX_FLAGS_SANITIZE}" -DCXX=${CMAKE_CXX_COMPILER}
                             -DCC=${CMAKE_C_COMPILER} "-DASAN_OPTIONS=detect_leaks=0:${BTFCUT_ASAN_OPTIONS}"
                             "-DUBSAN_OPTIONS=${BTFCUT_UBSAN_OPTIONS}")
endif()
add_test(NAME evaluator_example_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DGENERATOR=${CMAKE_GENERATOR} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/ldr_hfm10.codeBTF
          ${example_sanitize_flags} -P ${CMAKE_CURRENT_SOURCE_DIR}/example_build.cmake)
set_tests_properties(evaluator_example_find_package PROPERTIES TIMEOUT 300)

# The shared library holds the decoder alone (issue 16.1): symbols, exports and embedded kernels.
# In a Sanitize tree the sanitizers' own weak symbols (UBSan's function-type descriptors, -O1's
# uninlined library templates) are exported too: there only strong exports must be ours.
string(COMPARE EQUAL "${CMAKE_BUILD_TYPE}" "Sanitize" evaluator_sanitized)
add_test(NAME evaluator_library_contents
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:btfcut_evaluator> -DNM=${CMAKE_NM} -DSTRINGS=strings
          -DSANITIZED=${evaluator_sanitized} -P ${CMAKE_CURRENT_SOURCE_DIR}/library_contents.cmake)

# bench_evaluator's --mode/--backend filters keep the JSON keys and run only what was asked.
if(TARGET bench_evaluator)
  add_test(NAME bench_evaluator_filters
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_filters_test.py $<TARGET_FILE:bench_evaluator>
            ${CMAKE_CURRENT_SOURCE_DIR}/golden/ldr_hfm10.codeBTF)
  set_tests_properties(bench_evaluator_filters PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "filters: ok")
endif()
