# utils/Synthesizer: synthetic ground-truth BTFs. btfcut::synth renders and writes them (tests of
# the Preprocessor, Resampler and Compressor link it); `synthesizer` is the thin command line over it.
find_package(glm REQUIRED)

file(GLOB synth_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/synth/*.cpp)
add_library(btfcut_synth STATIC ${synth_sources})
add_library(btfcut::synth ALIAS btfcut_synth)
target_include_directories(btfcut_synth PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_synth PUBLIC btfcut::tools btfcut::imageio btfcut::pca_baseline glm::glm
                      PRIVATE Threads::Threads btfcut_warnings)

add_executable(synthesizer main.cpp)
target_link_libraries(synthesizer PRIVATE btfcut::synth CLI11::CLI11 btfcut_warnings)

if(BTFCUT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
