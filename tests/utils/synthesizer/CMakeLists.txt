# Tests of btfcut::synth: the model's physics (energy, shadows, anisotropy, HDR range), the three
# layouts' file names and encodings, defects, determinism, the strict material XML and the hard-case features.
btfcut_add_gtest(test_synthesizer
  SOURCES renderer_test.cpp dataset_writer_test.cpp material_xml_test.cpp hard_case_features_test.cpp non_periodic_features_test.cpp
  LIBS btfcut::synth)
