# tests/: GoogleTest suites mirroring the source tree; every test runs real kernels on PoCL and
# real files. Each test job gets its own PoCL kernel cache and temp dir (see btfcut_add_gtest).
find_package(GTest REQUIRED)
include(GoogleTest)

# One main() for all test binaries: it sets POCL_CACHE_DIR, BTFCUT_TEMP_DIR, BTFCUT_DATA_DIR and
# BTFCUT_BIN_DIR for this build tree (unless already set), so each test job has its own PoCL cache.
add_library(btfcut_test_main STATIC support/test_main.cpp)
target_link_libraries(btfcut_test_main PUBLIC GTest::gtest)
target_compile_definitions(btfcut_test_main PRIVATE
  BTFCUT_TEST_POCL_CACHE_DIR="${CMAKE_BINARY_DIR}/pocl-cache"
  BTFCUT_TEST_TEMP_DIR="${CMAKE_BINARY_DIR}/test-tmp"
  BTFCUT_TEST_DATA_DIR="${BTFCUT_DATA_DIR}"
  BTFCUT_TEST_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

# btfcut_add_gtest(<name> SOURCES <files...> LIBS <targets...> [FILTER <gtest filter>])
# FILTER keeps tests out of ctest that only make sense when run on purpose (e.g. "-Golden.Regenerate"),
# so that the suite never reports a skipped test.
function(btfcut_add_gtest name)
  cmake_parse_arguments(ARG "" "FILTER" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} btfcut_test_main btfcut_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set(filter)
  if(ARG_FILTER)
    set(filter TEST_FILTER ${ARG_FILTER})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 ${filter} PROPERTIES TIMEOUT 600)
endfunction()

btfcut_add_subdirectories()

# Every tracked C, C++ and OpenCL source as .clang-format has it (issue 16.6): scripts/format.sh
# rewrites them, this test lists the files that differ.
add_test(NAME format_check COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/format.sh --check)
set_tests_properties(format_check PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "files match .clang-format")
