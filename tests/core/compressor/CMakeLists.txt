# tests/core/compressor: the Compressor on small synthetic onionBTF files (8x8 texels, 4x3x5x5):
# codeBTF format, SSIM on hand-computed cases, kernels against their C++ references on PoCL,
# transforms, stages, end-to-end round trips, bad configs and the executable.
btfcut_add_gtest(test_compressor
  SOURCES test_data.cpp code_btf_test.cpp ssim_test.cpp transforms_test.cpp kernels_test.cpp cells_test.cpp
          pipeline_test.cpp executable_test.cpp state_test.cpp cache_test.cpp split_layouts_test.cpp quality_test.cpp
          default_quality_test.cpp pruning_test.cpp candidate_index_test.cpp rotated_onion.cpp modifiers_test.cpp material_set_test.cpp comparison_images_test.cpp
          resume_fingerprint_test.cpp leaf_refinement_test.cpp non_periodic_quality_test.cpp faults_test.cpp
          shards_test.cpp threads_and_memory_test.cpp factor_mode_test.cpp
  LIBS btfcut::compressor btfcut::imageio)  # imageio: the tests read the comparison images back
# Several tests run the executable (faults, memory budget, executable tests): build it with them.
add_dependencies(test_compressor compressor)

# range="auto" on HDR and LDR data through the compressor executable (docs/compressor.md, "HDR").
btfcut_add_gtest(test_hdr_range
  SOURCES test_data.cpp hdr_range_test.cpp
  LIBS btfcut::compressor)
add_dependencies(test_hdr_range compressor)
