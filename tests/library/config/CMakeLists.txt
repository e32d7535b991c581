# tests/library/config/: the XML configuration system (includes, markers, typed values, XPath).
btfcut_add_gtest(test_config
  SOURCES document_test.cpp include_test.cpp markers_test.cpp values_test.cpp
          check_all_used_test.cpp xpath_test.cpp flatten_test.cpp lists_test.cpp
  LIBS btfcut::tools)
