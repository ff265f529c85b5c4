# Micro-benchmarks (GRAINDRAG_BUILD_BENCHMARKS=ON): build/bench/graindrag_kernels_bench
find_package(benchmark REQUIRED)
add_executable(graindrag_kernels_bench kernels_bench.cpp)
target_link_libraries(graindrag_kernels_bench PRIVATE graindrag::engine benchmark::benchmark)
# One core's memory bandwidth inside and beyond the caches (the large-N floor of the step).
add_executable(graindrag_memory_bench memory_bandwidth.cpp)
target_link_libraries(graindrag_memory_bench PRIVATE graindrag_options benchmark::benchmark)
