ssl_add_layer(server_bridge/standin
  SOURCES
    sense/agent_message_writer.cpp
    sense/field_markings.cpp
    sense/view_geometry.cpp
    sense/vision_sensor.cpp
    sense/hearing_router.cpp
    rules/referee.cpp
    rules/referee_placement.cpp
    rules/referee_pass_mode.cpp
    rules/referee_fouls.cpp
    rules/beam_rule.cpp
    rules/team_roster.cpp
  PUBLIC_LIBS ssl_server_bridge ssl_core)
