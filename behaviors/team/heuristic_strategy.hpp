#pragma once
// The heuristic team: a Decision from the WorldState alone, the same on every player, so the
// players agree on who goes to the ball without negotiating (each estimates every teammate's
// cost from its world model, which hearing keeps shared). Play modes (protocol.md 9):
// - BeforeKickOff and Goal_*: beam to the kick-off position, then stand;
// - our kick-off, kick-in, corner, goal kick, free kicks and PlayOn: the best-placed player
//   kicks toward the goal when close enough, else toward the most advanced teammate ahead of
//   it, or up the field, unless an opponent is at the ball first: then it waits between the
//   ball and its goal until the ball is free; the others hold formation;
// - the opponents' set plays: hold formation, at least set_play_distance_m from the ball;
// - the goalie keeps between the ball and the goal centre and clears balls that come close.
#include <optional>

#include "agent/decision/decision.hpp"
#include "agent/world/world_state.hpp"
#include "behaviors/team/formation.hpp"

namespace ssl::behaviors {

class HeuristicStrategy {
 public:
  explicit HeuristicStrategy(const Formation& formation) : formation_(&formation) {}
  agent::Decision decide(const agent::WorldState& w) const;

  // Cost of reaching the ball from `position`: distance plus a detour when on the wrong side
  // (`goal_side`: the kick goes toward the opponent goal, so the wrong side is the far one).
  static double ball_cost(const Eigen::Vector2d& position, const Eigen::Vector2d& ball,
                          bool goal_side = true);
  // Whether this player is the one that goes to the ball (ties by lower unum).
  bool is_best_placed(const agent::WorldState& w) const;
  // Where the ball goes: goal, pass or clearance; in a pass_only formation, the nearest free
  // teammate, or with none known the nearest teammate's formation spot.
  Eigen::Vector2d kick_target(const agent::WorldState& w) const;
  // Whether an opponent is at the ball first (standing, within kOpponentAtBall_m of it and
  // clearly nearer than this player): then the player waits goal-side of the ball rather than
  // walk into the opponent's kick (block()).
  bool opponent_has_ball(const agent::WorldState& w) const;

 private:
  agent::Decision hold_formation(const agent::WorldState& w, bool keep_away) const;
  agent::Decision goalie(const agent::WorldState& w) const;
  agent::Decision block(const agent::WorldState& w) const;
  Eigen::Vector2d pass_target(const agent::WorldState& w) const;
  std::optional<Eigen::Vector2d> nearest_free_teammate(const agent::WorldState& w) const;
  const Formation* formation_;
};

}  // namespace ssl::behaviors
