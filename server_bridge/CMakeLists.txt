ssl_add_layer(server_bridge
  SOURCES
    codec/frame_codec.cpp
    codec/sexp_parser.cpp
    codec/sexp_writer.cpp
    robot/joint_id.cpp
    robot/robot_model.cpp
    percept/play_mode.cpp
    percept/percept.cpp
    percept/percept_decoder.cpp
    effector/action.cpp
    net/framed_socket.cpp
    net/agent_connection.cpp
    net/trainer_command.cpp
    net/monitor_state.cpp
    net/monitor_client.cpp
  PUBLIC_LIBS ssl_core Eigen3::Eigen Boost::headers Threads::Threads)

ssl_embed_text(TARGET ssl_server_bridge NAME robot_model_schema FILE robot/robot_model.xsd NAMESPACE ssl::server_bridge)
foreach(type 0 1 2 3 4)
  ssl_embed_text(TARGET ssl_server_bridge NAME nao_type${type}_xml FILE robot/data/nao_type${type}.xml
                 NAMESPACE ssl::server_bridge)
endforeach()
add_subdirectory(standin)
