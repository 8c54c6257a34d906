#include "envs/poc/poc_registry.hpp"

#include <string>

#include "envs/api/env_error.hpp"
#include "envs/poc/hidden_reward.hpp"
#include "envs/poc/hidden_reward_cycle_sweep.hpp"
#include "envs/poc/hidden_reward_heuristic.hpp"
#include "envs/poc/navigation.hpp"
#include "envs/poc/navigation_heuristic.hpp"
#include "envs/poc/pursuit.hpp"
#include "envs/poc/pursuit_heuristic.hpp"
#include "envs/poc/traffic.hpp"
#include "envs/poc/traffic_heuristic.hpp"

namespace ssl::envs::poc {
namespace {

// The worker's cap on episodes (a3c3.md 4); 0 turns it off.
ParamSpec episode_cap() {
  return {"max_episode_steps", ParamType::kInt, 500, 0, 1e7, "steps after which an episode is truncated (0: never)"};
}

HiddenRewardConfig hidden_reward_config(const ResolvedParams& p) {
  return {p.get_int("grid_size"), p.get_int("num_agents"), p.get_int("max_episode_steps")};
}
NavigationConfig navigation_config(const ResolvedParams& p) {
  return {p.get_int("grid_size"), p.get_int("num_agents"), p.get_int("max_episode_steps")};
}
PursuitConfig pursuit_config(const ResolvedParams& p) {
  return {p.get_int("grid_size"), p.get_int("num_predators"), p.get_int("num_prey"),
          p.get_int("window"), p.get_int("max_episode_steps")};
}
TrafficConfig traffic_config(const ResolvedParams& p) {
  return {p.get_int("num_cars"), p.get_int("intersections"), p.get_int("max_episode_steps"),
          p.get_bool("original_central_state")};
}

}  // namespace

void register_poc_envs(EnvRegistry& registry) {
  registry.add(EnvEntry{
      "poc/hidden_reward",
      "find an unseen target cell on a torus and gather on it (envs.md 3.1)",
      {{"grid_size", ParamType::kInt, 5, 2, 32, "side of the torus"},
       {"num_agents", ParamType::kInt, 4, 1, 16, "agents"},
       episode_cap(),
       {"memoryless_heuristic", ParamType::kBool, 0, 0, 0,
        "the baseline is the memoryless cycle sweep instead of the sweep-and-gather with memory"},
       {"memoryless_message_delay", ParamType::kInt, 0, 0, HiddenRewardCycleSweep::kMaxMessageDelay,
        "steps after which the memoryless sweep's agents read a teammate's flag (1: as A3C3 messages arrive)"}},
      [](const ResolvedParams& p) { return std::make_unique<HiddenReward>(hidden_reward_config(p)); },
      [](const ResolvedParams& p) -> std::unique_ptr<JointPolicy> {
        const HiddenRewardConfig c = hidden_reward_config(p);
        const int delay = p.get_int("memoryless_message_delay");
        if (p.get_bool("memoryless_heuristic")) {
          return std::make_unique<HiddenRewardCycleSweep>(c.grid_size, c.num_agents, delay);
        }
        if (delay != 0) {
          throw EnvError("poc/hidden_reward: memoryless_message_delay " + std::to_string(delay) +
                         " applies to the memoryless sweep only (set memoryless_heuristic=1)");
        }
        return std::make_unique<HiddenRewardHeuristic>(c.grid_size, c.num_agents);
      }});
  registry.add(EnvEntry{
      "poc/navigation",
      "cover every landmark, scored once at the end (envs.md 3.2)",
      {{"grid_size", ParamType::kInt, 15, 2, 64, "side of the torus"},
       {"num_agents", ParamType::kInt, 2, 1, 8, "agents, and as many landmarks"},
       episode_cap()},
      [](const ResolvedParams& p) { return std::make_unique<Navigation>(navigation_config(p)); },
      [](const ResolvedParams& p) {
        const NavigationConfig c = navigation_config(p);
        return std::make_unique<NavigationHeuristic>(c.grid_size, c.num_agents);
      }});
  registry.add(EnvEntry{
      "poc/pursuit",
      "predators with local windows hunt fleeing prey on a torus (envs.md 3.3)",
      {{"grid_size", ParamType::kInt, 17, 5, 64, "side of the torus"},
       {"num_predators", ParamType::kInt, 4, 1, 6, "predators (the agents)"},
       {"num_prey", ParamType::kInt, 4, 1, 32, "prey"},
       {"window", ParamType::kInt, 5, 1, 15, "width of the observed window (odd)"},
       episode_cap()},
      [](const ResolvedParams& p) { return std::make_unique<Pursuit>(pursuit_config(p)); },
      [](const ResolvedParams& p) { return std::make_unique<PursuitHeuristic>(pursuit_config(p)); }});
  registry.add(EnvEntry{
      "poc/traffic",
      "cars at a grid of intersections choose to stop or go (envs.md 3.4)",
      {{"num_cars", ParamType::kInt, 40, 1, 400, "cars (the agents)"},
       {"intersections", ParamType::kInt, 6, 1, 12, "crossings per axis"},
       episode_cap(),
       {"original_central_state", ParamType::kBool, 0, 0, 0,
        "the original's critic input with raw ids and its guard bug (a3c3.md quirk 12)"},
       {"queue_aware_heuristic", ParamType::kBool, 0, 0, 0,
        "the heuristic baseline also looks down the queue, knowing which cars move in this very step "
        "(stronger than the original's rule, and beyond what any car can know)"}},
      [](const ResolvedParams& p) { return std::make_unique<Traffic>(traffic_config(p)); },
      [](const ResolvedParams& p) {
        return std::make_unique<TrafficHeuristic>(traffic_config(p).num_cars, p.get_bool("queue_aware_heuristic"));
      }});
}

EnvRegistry poc_registry() {
  EnvRegistry registry;
  register_poc_envs(registry);
  return registry;
}

}  // namespace ssl::envs::poc
