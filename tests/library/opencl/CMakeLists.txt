# Tests of btf::opencl on the real driver (PoCL here): device selection, source loading with include
# inlining, program building and caching, launches.
btfcut_add_gtest(test_opencl
  SOURCES device_selection_test.cpp source_loader_test.cpp program_cache_test.cpp
  LIBS btfcut::tools)
