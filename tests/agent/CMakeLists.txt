ssl_add_test(agent_tests
  SOURCES
    synthetic_vision.cpp
    forward_kinematics_test.cpp
    orientation_filter_test.cpp
    egocentric_test.cpp
    landmark_pose_test.cpp
    self_localizer_test.cpp
    leg_odometry_test.cpp
    ball_filter_test.cpp
    team_message_test.cpp
    player_tracker_test.cpp
    game_state_tracker_test.cpp
    world_model_test.cpp
    observation_test.cpp
    soccer_actions_test.cpp
    received_messages_test.cpp
  LIBS ssl_agent)

ssl_add_fuzzer(team_message_fuzz SOURCES team_message_fuzz.cpp LIBS ssl_agent
               SEEDS ${PROJECT_SOURCE_DIR}/tests/fixtures/rcssserver3d-0.7.3/messages)
