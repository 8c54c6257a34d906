ssl_add_layer(behaviors
  SOURCES
    motion/foot_kick.cpp
    motion/joint_targets.cpp
    motion/keyframes.cpp
    motion/leg_ik.cpp
    motion/skill_params.cpp
    motion/walk_engine.cpp
    skills/walk_to.cpp
    skills/detour.cpp
    skills/stand.cpp
    skills/get_up.cpp
    skills/ball_approach.cpp
    skills/kick_to.cpp
    skills/head_scan.cpp
    skills/behaviour_registry.cpp
    player/player.cpp
    player/think_time.cpp
    player/agent_loop.cpp
    team/formation.cpp
    team/heuristic_strategy.cpp
    team/decision_clock.cpp
    team/trained_decision_clock.cpp
    team/policy_strategy.cpp
  PUBLIC_LIBS ssl_agent ssl_learning_policy ssl_server_bridge ssl_core)

ssl_embed_text(TARGET ssl_behaviors NAME skills_schema FILE schemas/skills.xsd NAMESPACE ssl::behaviors)
foreach(type 0 1 2 3 4)
  ssl_embed_text(TARGET ssl_behaviors NAME skills_type${type}_xml FILE data/skills_type${type}.xml
                 NAMESPACE ssl::behaviors)
endforeach()
ssl_embed_text(TARGET ssl_behaviors NAME formation_schema FILE schemas/formation.xsd NAMESPACE ssl::behaviors)
ssl_embed_text(TARGET ssl_behaviors NAME default_formation_xml FILE data/formation.xml NAMESPACE ssl::behaviors)

add_executable(ssl-agent ssl_agent_main.cpp)
target_link_libraries(ssl-agent PRIVATE ssl_behaviors ssl_compile_options CLI11::CLI11)
