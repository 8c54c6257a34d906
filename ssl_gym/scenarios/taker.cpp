#include "ssl_gym/scenarios/taker.hpp"

#include <cmath>

namespace ssl::gym {

agent::Decision take_ball(const agent::WorldState& w) {
  if (!w.ball.known) return agent::Decision::stand();
  const Eigen::Vector2d to_ball = w.ball.position - w.self.pose.position;
  const double heading = to_ball.norm() > 1e-3 ? std::atan2(to_ball.y(), to_ball.x()) : w.self.pose.heading_rad;
  return agent::Decision::walk_to({w.ball.position, heading});
}

}  // namespace ssl::gym
