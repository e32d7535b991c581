# Resampler measurements, not tests: the throughput benchmark (bench/run_benchmark.sh). The
# accuracy bench, which needs the Synthesizer's ground truth, is utils/Synthesizer/bench.
add_executable(resampler_bench_input bench_input.cpp)
target_link_libraries(resampler_bench_input PRIVATE btfcut::resampler btfcut_warnings)
