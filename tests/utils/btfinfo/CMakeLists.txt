btfcut_add_gtest(test_btfinfo SOURCES btfinfo_test.cpp LIBS btfcut::tools)
add_dependencies(test_btfinfo btfinfo)
