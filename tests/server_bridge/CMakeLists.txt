ssl_add_test(server_bridge_codec_tests
  SOURCES
    frame_codec_test.cpp
    sexp_parser_test.cpp
    percept_decoder_test.cpp
    action_test.cpp
    robot_model_test.cpp
  LIBS ssl_server_bridge)
