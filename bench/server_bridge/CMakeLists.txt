add_executable(bench_decode decode_bench.cpp)
target_link_libraries(bench_decode PRIVATE ssl_server_bridge benchmark::benchmark ssl_compile_options)
target_compile_definitions(bench_decode PRIVATE SSL_TEST_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures")
