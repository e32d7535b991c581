btfcut_add_gtest(test_cli SOURCES tool_test.cpp progress_test.cpp LIBS btfcut::common)
add_dependencies(test_cli synthesizer)
