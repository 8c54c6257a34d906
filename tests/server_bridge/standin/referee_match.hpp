#pragma once
// A referee and a world that applies its placements, driven by synthetic views (protocol.md 9).
#include <stdexcept>

#include "server_bridge/standin/rules/referee.hpp"

namespace ssl::standin::testing {

using server_bridge::PlayMode;

inline RobotView robot(Side side, int unum, double x, double y, double z = 0.385) {
  RobotView r;
  r.side = side;
  r.unum = unum;
  r.torso_m = {x, y, z};
  r.bounds_m = Eigen::AlignedBox2d(Eigen::Vector2d(x - 0.1, y - 0.1), Eigen::Vector2d(x + 0.1, y + 0.1));
  return r;
}

// One step per cycle; the robots' ball touches, contacts and pass requests last one cycle.
struct Match {
  Referee referee;
  RefereeView view;
  RefereeActions last;
  std::vector<CommittedFoul> fouls;  // all recorded so far

  explicit Match(RefereeMode mode = RefereeMode::kOn) : referee({}, 1, mode) {
    view.robots = {robot(Side::kLeft, 1, -14, 0), robot(Side::kLeft, 2, -3, 1), robot(Side::kRight, 1, 14, 0)};
    view.agent_count = 3;
  }
  RobotView& get(Side side, int unum) {
    for (auto& r : view.robots) {
      if (r.side == side && r.unum == unum) return r;
    }
    throw std::out_of_range("no such robot");
  }
  void apply(const RefereeActions& a) {
    if (a.move_ball_m) {
      view.ball_m = *a.move_ball_m;
      view.ball_velocity_m_s.setZero();
    }
    for (const auto& m : a.move_robots) {
      RobotView& r = get(m.side, m.unum);
      const Eigen::Vector2d shift = m.torso_m.head<2>() - r.torso_m.head<2>();
      r.torso_m = m.torso_m;
      r.bounds_m.translate(shift);
      r.velocity_m_s.setZero();
    }
  }
  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      last = referee.step(view);
      apply(last);
      fouls.insert(fouls.end(), last.fouls.begin(), last.fouls.end());
      for (auto& r : view.robots) r.touches_ball = false;
      view.pass_requests.clear();
      view.robot_contacts.clear();
    }
  }
  void trainer(const TrainerCommand& c) { apply(referee.apply(c, view)); }
  void touch(Side side, int unum) {
    get(side, unum).touches_ball = true;
    step();
  }
  void play_on() { trainer(trainer::SetPlayMode{PlayMode::kPlayOn}); }
  void ball(double x, double y, double z = 0.042, Eigen::Vector3d v = Eigen::Vector3d::Zero()) {
    view.ball_m = {x, y, z};
    view.ball_velocity_m_s = v;
  }
};

}  // namespace ssl::standin::testing
