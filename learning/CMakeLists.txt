ssl_add_layer(learning
  SOURCES
    nn/activation.cpp
    nn/mlp.cpp
    nn/init.cpp
    optim/adam.cpp
    optim/shared_parameters.cpp
    a3c3/a3c3_model.cpp
    a3c3/a3c3_net.cpp
    a3c3/message_credit.cpp
    a3c3/comm_channel.cpp
  PUBLIC_LIBS Eigen3::Eigen ssl_envs_api ssl_core Threads::Threads)
