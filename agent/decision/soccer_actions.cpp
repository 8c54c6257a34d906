#include "agent/decision/soccer_actions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ssl::agent {

namespace {

constexpr double kFullStrengthDistance_m = 15.0;

}  // namespace

SoccerActionSet actions_for(int team_size) {
  if (team_size < 1 || team_size > kTeamSize) {
    throw std::invalid_argument("actions_for: a team of " + std::to_string(team_size) + " players");
  }
  SoccerActionSet set;
  set.team_size = team_size;
  set.actions.push_back({SoccerActionKind::kStand, -1});
  set.actions.push_back({SoccerActionKind::kGetUp, -1});
  for (int k = 0; k < team_size - 1; ++k) set.actions.push_back({SoccerActionKind::kKickToTeammate, k});
  set.actions.push_back({SoccerActionKind::kMoveToFormation, -1});
  return set;
}

int teammate_unum(int k, int own_unum) {
  const int self = std::max(own_unum, 1);
  return k + 1 < self ? k + 1 : k + 2;
}

double kick_strength_for(double distance_m) { return std::clamp(distance_m / kFullStrengthDistance_m, 0.0, 1.0); }

Decision decision_for(const SoccerActionSet& set, int index, const WorldState& w,
                      const Eigen::Vector2d& formation_position) {
  if (index < 0 || index >= set.size()) {
    throw std::out_of_range("decision_for: action " + std::to_string(index) + " of " + std::to_string(set.size()));
  }
  const SoccerAction a = set.actions[static_cast<std::size_t>(index)];
  switch (a.kind) {
    case SoccerActionKind::kStand: return Decision::stand();
    case SoccerActionKind::kGetUp: return Decision{BehaviourId::kGetUp, {}, 0, {}};
    case SoccerActionKind::kKickToTeammate: {
      const int unum = teammate_unum(a.teammate, w.game.unum);
      const PlayerEstimate& mate = w.teammates[static_cast<std::size_t>(unum - 1)];
      if (!mate.known()) return Decision::stand();
      return Decision::kick_to(mate.position, kick_strength_for((mate.position - w.ball.position).norm()));
    }
    case SoccerActionKind::kMoveToFormation: {
      const Eigen::Vector2d to_ball = w.ball.position - formation_position;
      const double heading = w.ball.known && to_ball.norm() > 1e-3 ? std::atan2(to_ball.y(), to_ball.x()) : 0.0;
      return Decision::walk_to({formation_position, heading});
    }
  }
  return Decision::stand();
}

}  // namespace ssl::agent
