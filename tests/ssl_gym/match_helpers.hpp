#pragma once
// Small match configurations for the tests: short time limits, and the layouts a test needs.
#include <cmath>
#include <numbers>

#include "ssl_gym/match/match_env.hpp"
#include "ssl_gym/scenarios/soccer_scenarios.hpp"

namespace ssl::gym::testing {

inline MatchConfig quick(SoccerTask task, double time_limit_s) {
  MatchConfig c;
  c.task = std::move(task);
  c.task.time_limit_s = time_limit_s;
  c.server.seed = 3;
  return c;
}

// Action indices of a team of three (agent/decision/soccer_actions.hpp, layout v1).
inline constexpr int kStand = 0;
inline constexpr int kKickToFirstTeammate = 2;

}  // namespace ssl::gym::testing
