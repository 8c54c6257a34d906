ssl_add_layer(ssl_gym
  SOURCES
    pool/port_pair.cpp
    pool/server_command.cpp
    pool/child_registry.cpp
    pool/termination_guard.cpp
    pool/server_process.cpp
    pool/server_pool.cpp
    match/pass_judge.cpp
    match/field_truth.cpp
    match/task_judge.cpp
    match/match_session.cpp
    match/task_formation.cpp
    match/match_env.cpp
    scenarios/taker.cpp
    scenarios/soccer_scenarios.cpp
  PUBLIC_LIBS ssl_behaviors ssl_agent ssl_envs_api ssl_server_bridge ssl_core Threads::Threads)

# The stand-in this build makes is the pool's default server.
add_dependencies(ssl_ssl_gym ssl-standin)
target_compile_definitions(ssl_ssl_gym PRIVATE SSL_STANDIN_EXECUTABLE="$<TARGET_FILE:ssl-standin>")
