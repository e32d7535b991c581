# Tests of btfcut::synth: the model's physics (energy, shadows, anisotropy, HDR range), the three
# layouts' file names and encodings, defects, determinism and the strict material XML.
btfcut_add_gtest(test_synthesizer
  SOURCES renderer_test.cpp dataset_writer_test.cpp material_xml_test.cpp
  LIBS btfcut::synth)
