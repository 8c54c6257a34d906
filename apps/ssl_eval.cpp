// ssl-eval with the POC suite registered; see ssl_train.cpp for why it is not in learning/.
#include "envs/poc/poc_registry.hpp"
#include "learning/apps/eval_command.hpp"

int main(int argc, char** argv) {
  ssl::envs::EnvRegistry registry;
  ssl::envs::poc::register_poc_envs(registry);
  return ssl::learning::eval_command(argc, argv, registry);
}
