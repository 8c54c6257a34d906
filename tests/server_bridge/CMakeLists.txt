ssl_add_test(server_bridge_codec_tests
  SOURCES
    frame_codec_test.cpp
    sexp_parser_test.cpp
    percept_decoder_test.cpp
    action_test.cpp
    robot_model_test.cpp
    monitor_state_test.cpp
    trainer_command_test.cpp
  LIBS ssl_server_bridge)

ssl_add_test(server_bridge_net_tests
  SOURCES connection_test.cpp
  LIBS ssl_server_bridge)

set(_seeds ${PROJECT_SOURCE_DIR}/tests/fixtures/rcssserver3d-0.7.3/messages)
ssl_add_fuzzer(frame_fuzz SOURCES frame_fuzz.cpp LIBS ssl_server_bridge SEEDS ${_seeds})
ssl_add_fuzzer(sexp_fuzz SOURCES sexp_fuzz.cpp LIBS ssl_server_bridge SEEDS ${_seeds})
ssl_add_fuzzer(percept_fuzz SOURCES percept_fuzz.cpp LIBS ssl_server_bridge SEEDS ${_seeds})
add_subdirectory(conformance)
add_subdirectory(standin)
