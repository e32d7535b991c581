# Measurements over the Synthesizer's ground truth, not tests: resampler_accuracy renders
# materials, resamples them with each interpolator and prints the table of
# docs/accuracy-vs-time.md. It lives here, not in core/Resampler/bench, because core/ links nothing
# from utils/ (dependencies point from utils/ to core/). A bench/ folder: built, never installed.
if(TARGET btfcut::resampler)
  add_executable(resampler_accuracy resampler_accuracy.cpp)
  target_link_libraries(resampler_accuracy PRIVATE btfcut::resampler btfcut::synth btfcut_warnings)
endif()
