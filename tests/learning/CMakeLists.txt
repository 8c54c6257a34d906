ssl_add_test(learning_nn_tests
  SOURCES
    activation_test.cpp
    mlp_test.cpp
    init_test.cpp
    grad_clip_test.cpp
    adam_test.cpp
    shared_parameters_test.cpp
  LIBS ssl_learning)

ssl_add_test(learning_a3c3_tests
  SOURCES
    a3c3_net_test.cpp
    async_worker_test.cpp
    critic_input_test.cpp
    message_credit_test.cpp
  LIBS ssl_learning)

ssl_add_test(learning_training_tests
  SOURCES
    checkpoint_test.cpp
    experiment_test.cpp
    trainer_test.cpp
    commands_test.cpp
    policy_file_test.cpp
    policy_test.cpp
  LIBS ssl_learning ssl_envs_poc)
target_compile_definitions(learning_training_tests PRIVATE SSL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A binary of its own: it replaces the global operator new to count allocations.
ssl_add_test(learning_allocation_tests
  SOURCES allocation_test.cpp
  LIBS ssl_learning ssl_envs_poc)

ssl_add_fuzzer(policy_file_fuzz SOURCES policy_file_fuzz.cpp LIBS ssl_learning_policy
               SEEDS ${PROJECT_SOURCE_DIR}/tests/fixtures/policy_payloads)
