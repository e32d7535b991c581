# Tests of btf::factor: the truncated SVD (both methods, known ranks) and the transform coding of a
# channel (error against its argued bound, the step as the rate knob, the hard cases), and the
# factor decoder against the encoder's own decode.
btfcut_add_gtest(test_factor
  SOURCES truncated_svd_test.cpp transform_coding_test.cpp factor_decoder_test.cpp
  LIBS btfcut::tools)
