ssl_add_layer(server_bridge/standin
  SOURCES
    physics/materials.cpp
    physics/ode_handles.cpp
    physics/physics_world.cpp
    sense/agent_message_writer.cpp
  PUBLIC_LIBS ssl_server_bridge ssl_core PkgConfig::ODE)
