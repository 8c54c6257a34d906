# The stand-in's library is declared in server_bridge/standin/; until server_bridge/ adds that
# folder itself, bring it in from here so its tests can build.
if(NOT TARGET ssl_server_bridge_standin)
  add_subdirectory(${PROJECT_SOURCE_DIR}/server_bridge/standin ${CMAKE_BINARY_DIR}/server_bridge/standin)
endif()

ssl_add_test(standin_sense_tests
  SOURCES
    agent_message_writer_test.cpp
    vision_sensor_test.cpp
    hearing_router_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_rules_tests
  SOURCES
    referee_test.cpp
    referee_fouls_test.cpp
    beam_rule_test.cpp
    team_roster_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_self_collision_tests
  SOURCES self_collision_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_physics_guard_tests
  SOURCES physics_guard_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_concurrent_worlds_tests
  SOURCES concurrent_worlds_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_monitor_time_tests
  SOURCES monitor_time_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_tree_solver_tests
  SOURCES tree_constraint_solver_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_tree_step_tests
  SOURCES tree_step_test.cpp
  LIBS ssl_server_bridge_standin)
