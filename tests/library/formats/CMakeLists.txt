btfcut_add_gtest(test_formats SOURCES texel_file_test.cpp temp_btf_test.cpp onion_btf_test.cpp sample_codec_test.cpp
                 non_finite_read_test.cpp decoded_bounds_test.cpp golden_state_test.cpp golden_files_test.cpp
                 checksum_test.cpp factor_code_btf_test.cpp
                 LIBS btfcut::tools
                 # *.Regenerate rewrites golden/ and is run by hand only
                 FILTER "-*.Regenerate")
# codeBTF version 2: the Evaluator's golden files, read here by the format's reader too.
target_compile_definitions(test_formats PRIVATE BTFCUT_FORMATS_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                           BTFCUT_EVALUATOR_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/components/evaluator/golden")
