ssl_add_test(behaviors_tests
  SOURCES
    leg_ik_test.cpp
    keyframes_test.cpp
    behaviour_registry_test.cpp
  LIBS ssl_behaviors)

ssl_add_test(behaviors_standin_tests
  SOURCES
    skills_standin_test.cpp
  LIBS ssl_behaviors ssl_server_bridge_standin)

ssl_add_test(behaviors_ci_game_tests SERIAL
  SOURCES
    ci_game_test.cpp
  LIBS ssl_behaviors ssl_server_bridge_standin)
target_compile_definitions(behaviors_ci_game_tests PRIVATE SSL_BEHAVIORS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

ssl_add_test(behaviors_policy_tests
  SOURCES
    policy_strategy_test.cpp
  LIBS ssl_behaviors ssl_server_bridge_standin)
