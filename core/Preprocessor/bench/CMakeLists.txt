# Preprocessor benchmark (not a test): make_ubo_bench_set writes a 256x256 UBO2003-layout set of
# 81 x 81 JPEGs once; run_bench.sh runs the real executable on it under /usr/bin/time -v.
add_executable(make_ubo_bench_set make_ubo_bench_set.cpp)
target_link_libraries(make_ubo_bench_set PRIVATE btfcut::imageio Threads::Threads btfcut_warnings)
