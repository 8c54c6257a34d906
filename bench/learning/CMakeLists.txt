add_executable(bench_a3c3 a3c3_bench.cpp fma_peak.cpp)
target_link_libraries(bench_a3c3 PRIVATE ssl_learning ssl_envs_poc benchmark::benchmark ssl_compile_options)
