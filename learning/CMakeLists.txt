# The inference part (dense networks, policy files), which the agent links without the trainer.
ssl_add_layer(learning/nn
  SOURCES
    nn/activation.cpp
    nn/mlp.cpp
    nn/init.cpp
  PUBLIC_LIBS Eigen3::Eigen)
ssl_add_layer(learning/policy
  SOURCES
    policy/binary_file.cpp
    policy/policy_file.cpp
    policy/policy.cpp
  PUBLIC_LIBS ssl_learning_nn ssl_core Eigen3::Eigen)

ssl_add_layer(learning
  SOURCES
    optim/adam.cpp
    optim/shared_parameters.cpp
    a3c3/a3c3_model.cpp
    a3c3/a3c3_net.cpp
    a3c3/message_credit.cpp
    a3c3/comm_channel.cpp
    a3c3/critic_input.cpp
    a3c3/team_actor.cpp
    a3c3/worker.cpp
    a3c3/trainer.cpp
    a3c3/evaluation.cpp
    io/checkpoint.cpp
    io/policy_export.cpp
    io/metrics_csv.cpp
    experiment/experiment.cpp
    apps/train_command.cpp
    apps/eval_command.cpp
  PUBLIC_LIBS ssl_learning_policy ssl_learning_nn Eigen3::Eigen ssl_envs_api ssl_core Threads::Threads)
ssl_embed_text(TARGET ssl_learning NAME experiment_xsd FILE schemas/experiment.xsd NAMESPACE ssl::learning)

# The binaries link envs/poc too; only the library above is held to the layer rule.
if(TARGET ssl_envs_poc)
  add_subdirectory(apps)
endif()
