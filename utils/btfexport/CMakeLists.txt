# btfexport: onionBTF or codeBTF -> Bonn DFMF (.btf), so that tools reading the Bonn database's
# files (btflib and its kin) take our output. btfcut::btfexport is the library the tests link.
file(GLOB export_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/export/*.cpp)
add_library(btfcut_btfexport STATIC ${export_sources})
add_library(btfcut::btfexport ALIAS btfcut_btfexport)
target_include_directories(btfcut_btfexport PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_btfexport PUBLIC btfcut::tools btfcut::pca_baseline PRIVATE btfcut_warnings)

add_executable(btfexport main.cpp)
target_link_libraries(btfexport PRIVATE btfcut_btfexport btfcut_warnings)
