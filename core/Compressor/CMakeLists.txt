# core/Compressor: onionBTF -> codeBTF by the run-time assembled MLVQ pipeline (spec 6.3).
# btfcut::compressor holds all logic (the tests link it); `compressor` is the thin executable.
file(GLOB compressor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compress/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/compress/nodes/*.cpp)
add_library(btfcut_compressor STATIC ${compressor_sources})
add_library(btfcut::compressor ALIAS btfcut_compressor)
target_include_directories(btfcut_compressor PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_definitions(btfcut_compressor PRIVATE BTFCUT_VERSION="${PROJECT_VERSION}")
find_package(flann REQUIRED)  # libflann-dev: the candidate index (compress/candidate_index.h)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)  # FLANN's C++ headers include lz4.h
# Comparison images go through libbtfcut_images.so (btfcut/io/image_module.h): OpenImageIO is
# loaded only by runs that write them, not at every start (a quarter of a second).
target_link_libraries(btfcut_compressor PUBLIC btfcut::tools PRIVATE flann::flann_cpp PkgConfig::LZ4 btfcut_warnings)
add_dependencies(btfcut_compressor btfcut_images)

add_executable(compressor main.cpp)
target_link_libraries(compressor PRIVATE btfcut::compressor btfcut_warnings)
