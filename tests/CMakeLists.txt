# tests/: GoogleTest suites mirroring the source tree; every test runs real kernels on PoCL and
# real files. Each test job gets its own PoCL kernel cache and temp dir (see btfcut_add_gtest).
find_package(GTest REQUIRED)
include(GoogleTest)

set(BTFCUT_TEST_TEMP_DIR ${CMAKE_BINARY_DIR}/test-tmp)
set(BTFCUT_TEST_ENV
  "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache"
  "BTFCUT_TEMP_DIR=${BTFCUT_TEST_TEMP_DIR}"
  "BTFCUT_DATA_DIR=${BTFCUT_DATA_DIR}"
  "BTFCUT_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

# btfcut_add_gtest(<name> SOURCES <files...> LIBS <targets...>)
function(btfcut_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main btfcut_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "${BTFCUT_TEST_ENV}" TIMEOUT 600)
endfunction()

btfcut_add_subdirectories()
