# The binaries that join the learner to concrete environments. Their main() files include
# envs/poc and ssl_gym, which the learning layer may not, so they live in the top-level apps/ folder; the
# commands themselves (train_command, eval_command) are part of ssl_learning.
foreach(tool ssl-train ssl-eval)
  string(REPLACE "-" "_" _src ${tool})
  add_executable(${tool} ${PROJECT_SOURCE_DIR}/apps/${_src}.cpp)
  target_link_libraries(${tool} PRIVATE ssl_learning ssl_envs_poc ssl_ssl_gym ssl_compile_options)
endforeach()
