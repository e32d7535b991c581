# Resampler measurements, not tests: accuracy against the Synthesizer's ground truth
# (docs/accuracy-vs-time.md) and the throughput benchmark (bench/run_benchmark.sh).
# utils/ is configured after core/, so the Synthesizer is linked by its plain target name.
if(NOT "Synthesizer" IN_LIST BTFCUT_SKIP_COMPONENTS)
  add_executable(resampler_accuracy accuracy.cpp)
  target_link_libraries(resampler_accuracy PRIVATE btfcut_resampler btfcut_synth btfcut_warnings)
endif()
add_executable(resampler_bench_input bench_input.cpp)
target_link_libraries(resampler_bench_input PRIVATE btfcut::resampler btfcut_warnings)
