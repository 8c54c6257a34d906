#pragma once
// Replays a real-server trace's commands on the stand-in's physics alone, with the real server's
// timing: a command sent after percept k is realized before the step that percept k+2 is the
// first to show (fixtures traces/README.md). Beam noise is off, which the trace removes with a trainer move.
#include <Eigen/Core>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "server_bridge/codec/sexp_parser.hpp"
#include "server_bridge/robot/robot_model.hpp"
#include "server_bridge/standin/physics/physics_world.hpp"
#include "trace_file.hpp"

namespace ssl::standin::testing {

struct Sample {
  std::array<double, server_bridge::kJointCount> joint_deg{};
  Eigen::Vector3d head_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();
  double heading_deg = 0;
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_deg_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  std::vector<bool> touching;  // per touch sensor
  std::vector<double> force_z;
};

inline double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

class PhysicsReplay {
 public:
  PhysicsReplay(const std::string& trace, int robot_type)
      : commands_(trace + ".commands.csv"), model_(server_bridge::nao_model(robot_type)) {}

  std::vector<Sample> run(std::size_t percepts) {
    std::vector<Sample> out;
    // Percept k is sampled before the cycle's step (sense, act, step), so percept 0 shows the
    // robot as it was created and percept k the state after k steps.
    robot_ = world_.add_robot(model_, {0, -1, 1.5});
    out.push_back(sample());
    for (std::size_t p = 1; p < percepts; ++p) {
      apply(static_cast<int>(p) - 2);
      world_.step();
      out.push_back(sample());
    }
    return out;
  }

  PhysicsWorld& world() { return world_; }

 private:
  void apply(int row_cycle) {
    const auto row = commands_.row_of_cycle(row_cycle);
    if (!row) return;
    const std::string extra = commands_.text(*row, "agent_cmd_extra");
    if (extra.rfind("(init", 0) == 0) {
      world_.move_robot(robot_, {-14.2, 9.2, 0.4}, -std::numbers::pi / 2);  // first left slot, facing +x
    } else if (extra.rfind("(beam", 0) == 0) {
      server_bridge::SexpDocument doc;
      doc.parse(extra);
      const auto beam = doc.root().first();
      const double x = *core::parse_double(beam.child(1).atom());
      const double y = *core::parse_double(beam.child(2).atom());
      const double rot = *core::parse_double(beam.child(3).atom());
      world_.move_robot(robot_, {x, y, 0.4}, (rot - 90) * std::numbers::pi / 180);
    }
    const std::string trainer = commands_.text(*row, "trainer_cmd");
    if (!trainer.empty()) trainer_command(trainer);
    for (std::size_t j = 0; j < server_bridge::kJointCount; ++j) {
      const auto id = static_cast<server_bridge::JointId>(j);
      const std::string column = "v_" + std::string(server_bridge::effector_name(id));
      if (const auto v = commands_.number(*row, column)) world_.command_joint(robot_, id, *v);
    }
  }

  void trainer_command(const std::string& text) {
    server_bridge::SexpDocument doc;
    if (doc.parse(text)) return;
    for (const auto c : doc.root()) {
      auto vec = [](const server_bridge::SexpView& l) {
        return Eigen::Vector3d(*core::parse_double(l.child(1).atom()), *core::parse_double(l.child(2).atom()),
                               *core::parse_double(l.child(3).atom()));
      };
      if (c.head() == "ball") {
        if (const auto pos = c.find("pos"); pos.valid()) world_.set_ball_position(vec(pos));
        if (const auto vel = c.find("vel"); vel.valid()) world_.set_ball_velocity(vec(vel));
      } else if (c.head() == "agent") {
        if (const auto move = c.find("move"); move.valid()) {
          const double ang = *core::parse_double(move.child(4).atom());
          world_.move_robot(robot_, vec(move), ang * std::numbers::pi / 180);
        }
      }
    }
  }

  Sample sample() const {
    Sample s;
    for (std::size_t j = 0; j < server_bridge::kJointCount; ++j) {
      if (const auto a = world_.joint_angle_rad(robot_, static_cast<server_bridge::JointId>(j))) s.joint_deg[j] = deg(*a);
    }
    const auto head = world_.body_pose(robot_, model_.camera_body);
    s.head_m = head.position_m;
    const auto torso = world_.torso_pose(robot_);
    s.torso_m = torso.position_m;
    const Eigen::Vector3d forward = head.rotation.col(1);
    s.heading_deg = deg(std::atan2(forward.y(), forward.x()));
    s.acc = world_.accelerometer_m_s2(robot_);
    s.gyro_deg_s = world_.gyro_rad_s(robot_) * 180.0 / std::numbers::pi;
    s.ball_m = world_.ball_position();
    for (const auto& t : world_.touch_sensors(robot_)) {
      s.touching.push_back(t.measured);
      s.force_z.push_back(t.force_n.z());
    }
    return s;
  }

  TraceFile commands_;
  const server_bridge::RobotModel& model_;
  PhysicsWorld world_;
  int robot_ = -1;
};

}  // namespace ssl::standin::testing
