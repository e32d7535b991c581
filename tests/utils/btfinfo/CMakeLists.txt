btfcut_add_gtest(test_btfinfo SOURCES btfinfo_test.cpp LIBS btfcut::tools)
add_dependencies(test_btfinfo btfinfo)
target_compile_definitions(test_btfinfo PRIVATE BTFCUT_FORMATS_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/library/formats/golden"
                           BTFCUT_EVALUATOR_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/components/evaluator/golden")
