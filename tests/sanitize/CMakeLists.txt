# tests/sanitize: in a Sanitize tree, proof that the sanitizers are on and stop a program: a heap
# overflow, undefined behaviour and a leak of ours, each must be reported and the process fail;
# and a program that builds a kernel on PoCL must exit cleanly (the leak suppressions of
# cmake/sanitize/sanitizer_defaults.cpp: without them LeakSanitizer reports PoCL's and LLVM's
# caches at exit). Without these, a Sanitize stage that lost its flags, its halt_on_error or its
# defaults would pass silently or fail for no fault of ours.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  return()
endif()
add_executable(sanitizer_canary sanitizer_canary.cpp)
target_link_libraries(sanitizer_canary PRIVATE OpenCL::OpenCL btfcut_warnings)
set_target_properties(sanitizer_canary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(cases
  "overflow|ERROR: AddressSanitizer: heap-buffer-overflow"
  "undefined|runtime error: signed integer overflow"
  "leak|ERROR: LeakSanitizer: detected memory leaks")
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 what)
  list(GET parts 1 report)
  add_test(NAME sanitizer_reports_${what}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sanitizer_canary> -DCASE=${what} "-DREPORT=${report}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_report.cmake)
endforeach()
add_test(NAME sanitizer_pocl_program_exits_cleanly COMMAND sanitizer_canary pocl)
set_tests_properties(sanitizer_pocl_program_exits_cleanly PROPERTIES TIMEOUT 300
                     ENVIRONMENT "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache")
