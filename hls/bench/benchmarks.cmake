# Google Benchmark programs of hls/ (built when CPSDRIVE_BUILD_BENCHMARKS is on).
add_executable(cpsdrive-hls-bench bench/bench_qnet.cpp)
target_link_libraries(cpsdrive-hls-bench PRIVATE cpsdrive_golden benchmark::benchmark)
cpsdrive_warnings(cpsdrive-hls-bench)
