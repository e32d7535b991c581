btfcut_add_gtest(test_cli SOURCES tool_test.cpp progress_test.cpp LIBS btfcut::tools)
add_dependencies(test_cli synthesizer)

# --version of every tool that `cmake --install` installs (BTFCUT_TOOLS, cmake/BtfcutInstall.cmake).
btfcut_add_gtest(test_tool_version SOURCES version_test.cpp LIBS btfcut::tools)
add_dependencies(test_tool_version ${BTFCUT_TOOLS})
string(JOIN "," installedTools ${BTFCUT_TOOLS})
target_compile_definitions(test_tool_version PRIVATE
  BTFCUT_TEST_INSTALLED_TOOLS="${installedTools}" BTFCUT_TEST_PROJECT_VERSION="${PROJECT_VERSION}"
  BTFCUT_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
