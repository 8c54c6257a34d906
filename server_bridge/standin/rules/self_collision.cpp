#include "server_bridge/standin/rules/self_collision.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace ssl::standin {

using server_bridge::JointId;
using server_bridge::RobotModel;

namespace {

// CheckSeparatingPlane of boxcollider.cpp: `axis` is not normalised, `tolerance_m` is not
// scaled with it.
bool separates(const Eigen::Vector3d& d, const Eigen::Vector3d& axis, const OrientedBox& a,
               const OrientedBox& b, double tolerance_m) {
  double reach = 0;
  for (int i = 0; i < 3; ++i) {
    reach += std::abs((a.rotation.col(i) * (0.5 * a.size_m[i])).dot(axis));
    reach += std::abs((b.rotation.col(i) * (0.5 * b.size_m[i])).dot(axis));
  }
  return std::abs(d.dot(axis)) + tolerance_m > reach;
}

bool is_box_collider(const server_bridge::BodyModel& b) {
  return b.shape == server_bridge::BodyShape::kBox && b.collider != server_bridge::ColliderKind::kNone;
}

bool skipped(const RobotModel& m, int earlier, int later) {
  const auto& list = m.bodies[static_cast<std::size_t>(later)].not_collide_with;
  return std::find(list.begin(), list.end(), earlier) != list.end();
}

}  // namespace

bool boxes_collide(const OrientedBox& a, const OrientedBox& b, double tolerance_m) {
  const Eigen::Vector3d d = b.centre_m - a.centre_m;
  for (int i = 0; i < 3; ++i) {
    if (separates(d, a.rotation.col(i), a, b, tolerance_m)) return false;
    if (separates(d, b.rotation.col(i), a, b, tolerance_m)) return false;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (separates(d, a.rotation.col(i).cross(b.rotation.col(j)), a, b, tolerance_m)) return false;
    }
  }
  return true;
}

bool SelfCollisionRule::frozen(int robot, JointId joint) const {
  const auto it = clocks_.find(robot);
  return it != clocks_.end() && it->second[server_bridge::index_of(joint)].frozen;
}

SelfCollisionEvents SelfCollisionRule::step(const std::vector<SelfCollisionRobot>& robots, double game_time_s,
                                            bool paused) {
  SelfCollisionEvents out;
  const double slack = 0.5 * params_.step_s;
  if (!params_.freeze) return out;
  if (!paused) {
    for (const auto& r : robots) check(r, game_time_s, out);
  }
  // UpdateSelfCollisions: release after the frozen time, forget after the thaw time too; all at
  // once while paused.
  for (auto& [robot, clocks] : clocks_) {
    for (std::size_t j = 0; j < clocks.size(); ++j) {
      JointClock& c = clocks[j];
      if (!c.frozen_at_s) continue;
      const double elapsed = game_time_s - *c.frozen_at_s;
      if (c.frozen && (paused || elapsed >= params_.frozen_time_s - slack)) {
        c.frozen = false;
        out.changes.push_back({robot, static_cast<JointId>(j), false});
      }
      if (paused || elapsed >= params_.frozen_time_s + params_.thaw_time_s - slack) c.frozen_at_s.reset();
    }
  }
  return out;
}

void SelfCollisionRule::check(const SelfCollisionRobot& r, double now_s, SelfCollisionEvents& out) {
  const RobotModel& m = *r.model;
  std::vector<int> boxes;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    if (is_box_collider(m.bodies[b])) boxes.push_back(static_cast<int>(b));
  }
  auto box = [&](int b) {
    const auto i = static_cast<std::size_t>(b);
    return OrientedBox{r.body_centres_m[i], r.body_rotations[i], m.bodies[i].box_size_m};
  };
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t k = i + 1; k < boxes.size(); ++k) {
      const int a = boxes[i];
      const int b = boxes[k];
      if (skipped(m, a, b)) continue;
      if (!boxes_collide(box(a), box(b), params_.tolerance_m)) continue;
      SelfCollisionHit hit{r.robot, a, b, {}};
      RobotClocks& clocks = clocks_[r.robot];
      for (const int body : {a, b}) {
        for (const JointId joint : m.bodies[static_cast<std::size_t>(body)].freeze_joints) {
          JointClock& c = clocks[server_bridge::index_of(joint)];
          // Strictly after the frozen and thaw times; the release pass clears the clock at
          // the same boundary, so the slack only guards against rounding.
          if (c.frozen_at_s &&
              now_s - *c.frozen_at_s <= params_.frozen_time_s + params_.thaw_time_s + 0.5 * params_.step_s) {
            continue;
          }
          c.frozen_at_s = now_s;
          c.frozen = true;
          hit.frozen.push_back(joint);
          out.changes.push_back({r.robot, joint, true});
        }
      }
      out.hits.push_back(std::move(hit));
    }
  }
}

}  // namespace ssl::standin
