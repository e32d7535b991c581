# btfinfo: prints the header of any btfcut file and dumps one texel's angular data as CSV.
add_library(btfcut_btfinfo STATIC file_summary.cpp texel_dump.cpp)
add_library(btfcut::btfinfo ALIAS btfcut_btfinfo)
target_include_directories(btfcut_btfinfo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(btfcut_btfinfo PUBLIC btfcut::tools PRIVATE btfcut_warnings)

add_executable(btfinfo main.cpp)
target_link_libraries(btfinfo PRIVATE btfcut_btfinfo btfcut_warnings)
