ssl_add_layer(server_bridge/standin
  SOURCES
    physics/materials.cpp
    physics/ode_handles.cpp
    physics/physics_world.cpp
    game/agent_commands.cpp
    game/scene_graph_writer.cpp
    game/simulation.cpp
    server/standin_server.cpp
    sense/agent_message_writer.cpp
  PUBLIC_LIBS ssl_server_bridge ssl_core PkgConfig::ODE Boost::headers Threads::Threads)

add_executable(ssl-standin ssl_standin_main.cpp)
target_link_libraries(ssl-standin PRIVATE ssl_server_bridge_standin ssl_compile_options)
