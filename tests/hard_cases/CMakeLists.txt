# tests/hard_cases: the hard-case suite (docs/hard-cases.md). Each case synthesizes one material of
# data/materials/hard/ and runs it through the real tools, then reads every output back.
btfcut_add_gtest(test_hard_cases
  SOURCES chain.cpp hard_cases_test.cpp
  LIBS btfcut::Evaluator btfcut::synth btfcut::tools btfcut::imageio)
add_dependencies(test_hard_cases synthesizer preprocessor resampler compressor previewer)
