# tests/utils/btfexport: btfexport as users run it, its .btf read back through the Preprocessor's
# Bonn reader and compared with the onionBTF (written here) and a golden codeBTF (decoded).
btfcut_add_gtest(test_btfexport SOURCES btfexport_test.cpp LIBS btfcut::btfexport btfcut::preprocessor)
target_compile_definitions(test_btfexport PRIVATE
  BTFCUT_EXPORT_GOLDEN_CODEBTF="${CMAKE_SOURCE_DIR}/tests/components/evaluator/golden/hdr_hfm10.codeBTF")
add_dependencies(test_btfexport btfexport)
