ssl_add_layer(envs/api
  SOURCES
    env_params.cpp
    env_registry.cpp
    episode_rollout.cpp
    message_routing.cpp
    multi_agent_env.cpp
    random_policy.cpp
    rng.cpp
  PUBLIC_LIBS ssl_core Eigen3::Eigen)
