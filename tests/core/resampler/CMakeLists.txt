# Tests of the Resampler: grid, kNN, the RBF solve (stability cases), the OpenCL kernels against
# their C++ reference on PoCL, and whole runs on analytic tempBTFs (library and executable).
btfcut_add_gtest(test_resampler
  SOURCES discretization_test.cpp knn_test.cpp rbf_solver_test.cpp rbf_opencl_test.cpp resampler_test.cpp
          tabulated_directions_test.cpp
  LIBS btfcut::resampler btfcut::tools)
add_dependencies(test_resampler resampler)
# Where the bundled configs are when the test environment does not say (see resampler_test.cpp).
