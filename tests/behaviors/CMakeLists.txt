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
