# core/Resampler: tempBTF -> onionBTF, Onion-Slices resampling with NN / RBF (CPU) / RBF (OpenCL).
# btfcut::resampler holds all logic (tests and benchmarks link it); `resampler` is the thin executable.
find_package(flann REQUIRED)  # libflann-dev; its C++ headers include lz4.h
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

file(GLOB resampler_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/resample/*.cpp)
add_library(btfcut_resampler STATIC ${resampler_sources})
add_library(btfcut::resampler ALIAS btfcut_resampler)
target_include_directories(btfcut_resampler PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_resampler PUBLIC btfcut::tools
                      PRIVATE flann::flann_cpp PkgConfig::LZ4 Threads::Threads btfcut_warnings)

add_executable(resampler main.cpp)
target_link_libraries(resampler PRIVATE btfcut::resampler btfcut_warnings)

if(BTFCUT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
