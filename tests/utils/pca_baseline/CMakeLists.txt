# tests/utils/pca_baseline: the PCA baseline's pcaBTF format, C++ and OpenCL (PoCL) decoding,
# hard cases, and the pca_baseline executable on a synthesized, preprocessed, resampled material.
btfcut_add_gtest(test_pca_baseline
  SOURCES pca_test_data.cpp format_test.cpp decode_test.cpp hard_cases_test.cpp tool_test.cpp
  LIBS btfcut::pca_baseline)
add_dependencies(test_pca_baseline pca_baseline synthesizer preprocessor resampler)
