ssl_add_layer(server_bridge/standin
  SOURCES
    physics/materials.cpp
    physics/ode_handles.cpp
    physics/physics_world.cpp
    physics/tree_constraint_solver.cpp
    physics/robot_constraints.cpp
    game/agent_commands.cpp
    game/scene_graph_writer.cpp
    game/simulation.cpp
    server/standin_server.cpp
    sense/agent_message_writer.cpp
    sense/field_markings.cpp
    sense/view_geometry.cpp
    sense/vision_sensor.cpp
    sense/hearing_router.cpp
    rules/referee.cpp
    rules/referee_placement.cpp
    rules/referee_pass_mode.cpp
    rules/referee_fouls.cpp
    rules/referee_contacts.cpp
    rules/referee_reposition.cpp
    rules/beam_rule.cpp
    rules/self_collision.cpp
    rules/team_roster.cpp
  PUBLIC_LIBS ssl_server_bridge ssl_core PkgConfig::ODE Boost::headers Threads::Threads)

add_executable(ssl-standin ssl_standin_main.cpp)
target_link_libraries(ssl-standin PRIVATE ssl_server_bridge_standin ssl_compile_options)
