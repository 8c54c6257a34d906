ssl_add_test(envs_api_tests
  SOURCES
    api/env_params_test.cpp
    api/env_registry_test.cpp
    api/episode_rollout_test.cpp
    api/message_routing_test.cpp
    api/multi_agent_env_test.cpp
    api/rng_test.cpp
  LIBS ssl_envs_api)

ssl_add_test(envs_poc_tests
  SOURCES
    poc/heuristics_test.cpp
    poc/hidden_reward_test.cpp
    poc/navigation_test.cpp
    poc/poc_registry_test.cpp
    poc/pursuit_test.cpp
    poc/traffic_test.cpp
  LIBS ssl_envs_poc)
