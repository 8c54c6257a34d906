ssl_add_test(standin_conformance_tests
  SOURCES physics_conformance_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_server_tests
  SOURCES server_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_test(standin_rules_via_trainer_tests
  SOURCES rules_via_trainer_test.cpp fouls_via_trainer_test.cpp
  LIBS ssl_server_bridge_standin)

ssl_add_fuzzer(standin_agent_input_fuzz
  SOURCES agent_input_fuzz.cpp
  LIBS ssl_server_bridge_standin
  SEEDS ${PROJECT_SOURCE_DIR}/tests/fixtures/standin_agent_messages)

ssl_add_test(standin_determinism_tests
  SOURCES determinism_test.cpp
  LIBS ssl_server_bridge_standin)
