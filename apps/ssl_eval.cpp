// ssl-eval with the POC suite and the soccer scenarios registered; see ssl_train.cpp for why it is not in learning/.
#include "envs/poc/poc_registry.hpp"
#include "learning/apps/eval_command.hpp"
#include "ssl_gym/scenarios/soccer_scenarios.hpp"

int main(int argc, char** argv) {
  ssl::envs::EnvRegistry registry;
  ssl::envs::poc::register_poc_envs(registry);
  ssl::gym::register_soccer_envs(registry);
  return ssl::learning::eval_command(argc, argv, registry);
}
