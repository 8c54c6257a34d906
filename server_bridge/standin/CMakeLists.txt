ssl_add_layer(server_bridge/standin
  SOURCES
    sense/agent_message_writer.cpp
  PUBLIC_LIBS ssl_server_bridge ssl_core)
