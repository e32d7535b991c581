# tests/core/preprocessor: the Preprocessor on real files written by the Synthesizer (tiny sets:
# 8x8 texels, a few directions) - readers, reshaper paths, every error case, the executable.
btfcut_add_gtest(test_preprocessor
  SOURCES test_sets.cpp names_test.cpp readers_test.cpp reshaper_test.cpp errors_test.cpp
          executable_test.cpp bonn_test.cpp
  LIBS btfcut::preprocessor btfcut::synth)
