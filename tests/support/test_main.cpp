// The main() of every test binary: sets the test environment (PoCL kernel cache, temp, data and
// bin folders of this build tree) unless the caller set it, then runs GoogleTest. Doing it here
// rather than through ctest properties means a test binary run by hand behaves the same.
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv) {
  setenv("POCL_CACHE_DIR", BTFCUT_TEST_POCL_CACHE_DIR, /*overwrite=*/0);
  setenv("BTFCUT_TEMP_DIR", BTFCUT_TEST_TEMP_DIR, 0);
  setenv("BTFCUT_DATA_DIR", BTFCUT_TEST_DATA_DIR, 0);
  setenv("BTFCUT_BIN_DIR", BTFCUT_TEST_BIN_DIR, 0);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
