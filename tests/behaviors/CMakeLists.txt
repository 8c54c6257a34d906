ssl_add_test(behaviors_tests
  SOURCES
    leg_ik_test.cpp
    walk_engine_test.cpp
    foot_kick_test.cpp
    formation_test.cpp
    joint_control_test.cpp
    keyframes_test.cpp
    behaviour_registry_test.cpp
    decision_clock_test.cpp
    trained_decision_clock_test.cpp
    heuristic_strategy_test.cpp
    detour_test.cpp
    ball_approach_test.cpp
    get_up_test.cpp
    kick_to_test.cpp
  LIBS ssl_behaviors)
target_compile_definitions(behaviors_tests PRIVATE SSL_BEHAVIORS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

ssl_add_test(behaviors_standin_tests
  SOURCES
    skills_standin_test.cpp
  LIBS ssl_behaviors ssl_server_bridge_standin)

ssl_add_test(behaviors_ci_game_tests SERIAL
  SOURCES
    ci_game_test.cpp
  LIBS ssl_behaviors ssl_server_bridge_standin)
target_compile_definitions(behaviors_ci_game_tests PRIVATE SSL_BEHAVIORS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The league's way of starting a team: start.sh's 11 players on a sync-mode stand-in, kill.sh.
add_test(NAME behaviors.full_team_start_kill
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_team_test.sh $<TARGET_FILE:ssl-standin> $<TARGET_FILE:ssl-agent>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(behaviors.full_team_start_kill PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

ssl_add_test(behaviors_policy_tests
  SOURCES
    policy_strategy_test.cpp
  LIBS ssl_behaviors ssl_server_bridge_standin)

# Decision lengths that make no sense are refused before joining, with what is wrong.
add_test(NAME behaviors.agent_refuses_bad_decision_cycles COMMAND ssl-agent --decision-cycles 0:10)
set_tests_properties(behaviors.agent_refuses_bad_decision_cycles PROPERTIES
  PASS_REGULAR_EXPRESSION "--decision-cycles: '0:10': the shortest decision is 0 cycles \\(at least 1\\)")
