# core/Preprocessor: raw BTF image folders (UBO2003, UTIA, ATRIUM HDR) and Bonn .btf files -> tempBTF (spec 6.2.1).
# btfcut::preprocessor holds all logic (the tests link it); `preprocessor` is the thin executable.
file(GLOB preprocessor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/preprocess/*.cpp)
add_library(btfcut_preprocessor STATIC ${preprocessor_sources})
add_library(btfcut::preprocessor ALIAS btfcut_preprocessor)
target_include_directories(btfcut_preprocessor PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_preprocessor PUBLIC btfcut::tools btfcut::imageio Eigen3::Eigen
                      PRIVATE Threads::Threads btfcut_warnings)

add_executable(preprocessor main.cpp)
target_link_libraries(preprocessor PRIVATE btfcut::preprocessor btfcut_warnings)

if(BTFCUT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
