// ssl-train with the POC suite and the soccer scenarios registered. It sits above the learning,
// envs/poc and ssl_gym layers (DESIGN.md puts the binaries that join them on top), so it is
// not in learning/.
#include "envs/poc/poc_registry.hpp"
#include "learning/apps/train_command.hpp"
#include "ssl_gym/scenarios/soccer_scenarios.hpp"

int main(int argc, char** argv) {
  ssl::envs::EnvRegistry registry;
  ssl::envs::poc::register_poc_envs(registry);
  ssl::gym::register_soccer_envs(registry);
  return ssl::learning::train_command(argc, argv, registry);
}
