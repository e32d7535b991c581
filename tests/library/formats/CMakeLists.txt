btfcut_add_gtest(test_formats SOURCES texel_file_test.cpp temp_btf_test.cpp onion_btf_test.cpp sample_codec_test.cpp
                 non_finite_read_test.cpp
                 LIBS btfcut::tools)
