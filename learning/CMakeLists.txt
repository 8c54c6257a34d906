ssl_add_layer(learning
  SOURCES
    nn/activation.cpp
    nn/mlp.cpp
    nn/init.cpp
    optim/adam.cpp
    optim/shared_parameters.cpp
  PUBLIC_LIBS Eigen3::Eigen ssl_core Threads::Threads)
