#pragma once
// Where the referee (and the trainer's (repos ...)) puts a robot it takes out of play
// (SoccerRuleAspect::RepositionOutsidePos): x by uniform number on its own side, y just outside
// the sideline away from the ball, 1 m up. The referee sets it down at AgentRadius instead
// (FoulHoldTime > 0); the trainer's (repos) drops it from there.
#include <Eigen/Core>

#include "server_bridge/percept/play_mode.hpp"
#include "server_bridge/standin/rules/rule_params.hpp"

namespace ssl::standin {

inline Eigen::Vector3d reposition_outside_position(server_bridge::Side side, int unum, double ball_y,
                                                   const RuleParams& params) {
  const double x_factor = side == server_bridge::Side::kLeft ? -0.6 : 0.6;
  const double y_factor = ball_y < 0 ? 1.0 : -1.0;
  return {x_factor * (7 - unum), (params.field_width / 2 + 0.5) * y_factor, 1.0};
}

}  // namespace ssl::standin
