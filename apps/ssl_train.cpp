// ssl-train with the POC suite registered. It sits above both the learning and the envs/poc
// layers (DESIGN.md puts the binaries that join them on top), so it is not in learning/.
#include "envs/poc/poc_registry.hpp"
#include "learning/apps/train_command.hpp"

int main(int argc, char** argv) {
  ssl::envs::EnvRegistry registry;
  ssl::envs::poc::register_poc_envs(registry);
  return ssl::learning::train_command(argc, argv, registry);
}
