add_executable(bench_skills bench_skills.cpp)
target_include_directories(bench_skills PRIVATE ${PROJECT_SOURCE_DIR}/tests/behaviors)
target_link_libraries(bench_skills PRIVATE ssl_behaviors ssl_server_bridge_standin ssl_compile_options)

# Time to kick from random starts around the ball, and where it goes (approach, alignment, stop).
add_executable(bench_kick_approach bench_kick_approach.cpp)
target_include_directories(bench_kick_approach PRIVATE ${PROJECT_SOURCE_DIR}/tests/behaviors)
target_link_libraries(bench_kick_approach PRIVATE ssl_behaviors ssl_server_bridge_standin ssl_compile_options)

# Think time over a recorded 3 v 3 match, replayed per agent.
add_executable(bench_think bench_think.cpp)
target_include_directories(bench_think PRIVATE ${PROJECT_SOURCE_DIR}/tests/behaviors)
target_link_libraries(bench_think PRIVATE ssl_behaviors ssl_server_bridge_standin ssl_compile_options)
target_compile_definitions(bench_think PRIVATE SSL_BEHAVIORS_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/behaviors/data")

# Falls per minute in a heuristic 3 v 3 or 11 v 11 game, counted from the monitor's ground truth.
add_executable(bench_game bench_game.cpp)
target_include_directories(bench_game PRIVATE ${PROJECT_SOURCE_DIR}/tests/behaviors)
target_link_libraries(bench_game PRIVATE ssl_behaviors ssl_server_bridge_standin ssl_compile_options)
target_compile_definitions(bench_game PRIVATE SSL_BEHAVIORS_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/behaviors/data")

# Skill tuners: CMA-ES on the in-process stand-in, writing patched skills files (see each one's
# header comment for its use).
foreach(t tune_walk tune_get_up tune_kick)
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/behaviors)
  target_link_libraries(${t} PRIVATE ssl_behaviors ssl_server_bridge_standin ssl_compile_options)
  target_compile_definitions(${t} PRIVATE SSL_SHIPPED_SKILLS_DIR="${PROJECT_SOURCE_DIR}/behaviors/data")
endforeach()
