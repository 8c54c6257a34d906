ssl_add_layer(envs/poc
  SOURCES
    hidden_reward.cpp
    hidden_reward_cycle_sweep.cpp
    hidden_reward_heuristic.cpp
    navigation.cpp
    navigation_heuristic.cpp
    poc_registry.cpp
    pursuit.cpp
    pursuit_heuristic.cpp
    pursuit_prey.cpp
    traffic.cpp
    traffic_heuristic.cpp
  PUBLIC_LIBS ssl_envs_api ssl_core)
