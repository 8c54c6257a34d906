add_executable(ssl_gym_pool_holder pool_holder.cpp)
target_link_libraries(ssl_gym_pool_holder PRIVATE ssl_ssl_gym ssl_compile_options)

# SERIAL: these start server processes and time their detection.
ssl_add_test(ssl_gym_pool_tests SERIAL
  SOURCES
    server_process_test.cpp
    server_pool_test.cpp
    termination_test.cpp
  LIBS ssl_ssl_gym)
add_dependencies(ssl_gym_pool_tests ssl_gym_pool_holder)
target_compile_definitions(ssl_gym_pool_tests PRIVATE SSL_GYM_POOL_HOLDER="$<TARGET_FILE:ssl_gym_pool_holder>")

ssl_add_test(ssl_gym_match_unit_tests
  SOURCES
    pass_judge_test.cpp
    field_truth_test.cpp
    task_judge_test.cpp
  LIBS ssl_ssl_gym)

# SERIAL: each runs matches on servers of its own and times fault detection.
ssl_add_test(ssl_gym_match_tests SERIAL
  SOURCES
    match_env_test.cpp
    match_fault_test.cpp
    match_baselines_test.cpp
  LIBS ssl_ssl_gym)
