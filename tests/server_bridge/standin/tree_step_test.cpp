// The stand-in's two ways of stepping a robot give the same motion: ODE's dWorldStep for
// everything, and TreeConstraintSolver for robots that touch only the static world.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "server_bridge/robot/robot_model.hpp"
#include "server_bridge/standin/physics/physics_world.hpp"

namespace ssl::standin {
namespace {

using server_bridge::JointId;
using server_bridge::kJointCount;

// Head and arms swinging hard into their stops, the legs bending and stretching a little.
void command(PhysicsWorld& w, int robot, int cycle) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const auto id = static_cast<JointId>(j);
    const std::string name(server_bridge::effector_name(id));
    const bool leg = name[1] == 'l';
    const double phase = 0.07 * cycle + 0.5 * static_cast<double>(j);
    w.command_joint(robot, id, (leg ? 0.6 : 4.0) * std::sin(phase));
  }
}

struct Pair {
  PhysicsWorld tree, ode;
  int a = -1, b = -1;
  explicit Pair(const server_bridge::RobotModel& model) {
    ode.set_tree_solver(false);
    for (auto* w : {&tree, &ode}) {
      const int r = w->add_robot(model, {0, -1, 1.5});
      w->move_robot(r, {-3, 2, 0.4}, 0.3);
      (w == &tree ? a : b) = r;
    }
  }
  double worst_body_gap_m() const {
    double worst = 0;
    for (std::size_t i = 0; i < tree.model(a).bodies.size(); ++i) {
      const int k = static_cast<int>(i);
      worst = std::max(worst, (tree.body_pose(a, k).position_m - ode.body_pose(b, k).position_m).norm());
    }
    return worst;
  }
};

TEST(TreeStep, EveryTypeMovesAsUnderOdeAlone) {
  for (int type = 0; type < 5; ++type) {
    const auto model = server_bridge::nao_model(type);
    Pair p(model);
    int by_tree = 0;
    double worst_first = 0, worst = 0;
    for (int cycle = 0; cycle < 200; ++cycle) {
      command(p.tree, p.a, cycle);
      command(p.ode, p.b, cycle);
      p.tree.step();
      p.ode.step();
      by_tree += p.tree.robots_solved_by_tree_last_step();
      const double gap = p.worst_body_gap_m();
      worst = std::max(worst, gap);
      if (cycle >= 20) continue;
      worst_first = gap;
      // Standing on its feet the same way: the feet's pressure sensors agree, far inside the
      // 0.01 N the perceptor prints (a foot's four contacts share its load by their cfm alone).
      const auto& ta = p.tree.touch_sensors(p.a);
      const auto& tb = p.ode.touch_sensors(p.b);
      ASSERT_EQ(ta.size(), tb.size());
      for (std::size_t s = 0; s < ta.size(); ++s) {
        EXPECT_EQ(ta[s].measured, tb[s].measured);
        EXPECT_LT((ta[s].force_n - tb[s].force_n).norm(), 1e-3 + 1e-4 * tb[s].force_n.norm())
            << "type " << type;
        EXPECT_LT((ta[s].centre_m - tb[s].centre_m).norm(), 1e-4) << "type " << type;  // printed in mm
      }
    }
    // Rounding apart for 20 steps; after that the two drift as any two runs differing in the
    // last bit do (a swinging robot amplifies it), and only the share of steps is checked.
    std::printf(
        "figure: type %d: %d of 200 steps solved over the tree; body gap %.2g m after 20 steps, %.2g m "
        "at most in 200\n",
        type, by_tree, worst_first, worst);
    EXPECT_GE(by_tree, 190) << "type " << type;
    EXPECT_LT(worst_first, 1e-6) << "type " << type;
  }
}

TEST(TreeStep, EveryStepOfAFallAndItsStruggleOnTheGroundIsOdesToRounding) {
  // Each step starts both worlds from the same state, so chaos cannot hide a difference: a
  // robot thrown over by its legs, then kicking on the ground with many parts in contact.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> speed(-6, 6);
  for (int type : {0, 4}) {
    const auto model = server_bridge::nao_model(type);
    Pair p(model);
    double worst = 0;
    int by_tree = 0, lying = 0;
    std::size_t most_contacts = 0;
    for (int cycle = 0; cycle < 300; ++cycle) {
      if (cycle == 30 || cycle == 150) p.tree.set_body_velocity(p.a, 0, {2.5, 0.8, 0}, {0, 0, 0});  // shoves
      for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        p.ode.set_body_state(p.b, static_cast<int>(b), p.tree.body_state(p.a, static_cast<int>(b)));
        p.tree.set_body_state(p.a, static_cast<int>(b), p.tree.body_state(p.a, static_cast<int>(b)));
      }
      for (std::size_t j = 0; j < kJointCount; ++j) {
        if (cycle % 10 != 0) continue;
        const double v = speed(rng);
        p.tree.command_joint(p.a, static_cast<JointId>(j), v);
        p.ode.command_joint(p.b, static_cast<JointId>(j), v);
      }
      p.tree.step();
      p.ode.step();
      by_tree += p.tree.robots_solved_by_tree_last_step();
      lying += p.tree.torso_pose(p.a).position_m.z() < 0.2;
      most_contacts = std::max(most_contacts, p.tree.contacts_last_step());
      worst = std::max(worst, p.worst_body_gap_m());
    }
    std::printf(
        "figure: type %d: %d of 300 steps over the tree, %d lying (torso under 0.2 m), up to %zu contacts; "
        "worst "
        "one-step gap %.2g m\n",
        type, by_tree, lying, most_contacts, worst);
    EXPECT_GE(by_tree, 290);
    EXPECT_GT(lying, 50) << "type " << type;  // it did lie on the ground
    EXPECT_GE(most_contacts, 8u) << "type " << type;
    EXPECT_LT(worst, 1e-8);
  }
}

TEST(TreeStep, ARobotTouchingTheBallIsLeftToOde) {
  const auto model = server_bridge::nao_model(0);
  PhysicsWorld w;
  const int r = w.add_robot(model, {0, -1, 1.5});
  w.move_robot(r, {0, 0, 0.4}, 0);
  w.place_ball({3, 3, 0.042});
  for (int i = 0; i < 30; ++i) {
    w.command_joint(r, JointId::kNeckYaw, std::sin(0.2 * i));
    w.step();
  }
  EXPECT_EQ(w.robots_solved_by_tree_last_step(), 1);
  // The ball dropped on the torso from just above: the robot and the ball are one problem.
  const Eigen::Vector3d torso = w.torso_pose(r).position_m;
  w.set_ball_position(torso + Eigen::Vector3d(0, 0, 0.12));
  w.set_ball_velocity({0, 0, -1});
  bool handed_over = false;
  for (int i = 0; i < 20 && !handed_over; ++i) {
    w.command_joint(r, JointId::kNeckYaw, std::sin(0.2 * i));
    w.step();
    handed_over = w.touched_ball(r) && w.robots_solved_by_tree_last_step() == 0;
  }
  EXPECT_TRUE(handed_over);
}

TEST(TreeStep, ARobotAtRestFallsAsleepAsUnderOde) {
  // The robots' auto-disable is the stand-in's own; it must put a still robot to sleep on the
  // same step as ODE's rule did.
  const auto model = server_bridge::nao_model(2);
  Pair p(model);
  int asleep_tree = -1, asleep_ode = -1;
  for (int cycle = 0; cycle < 400 && (asleep_tree < 0 || asleep_ode < 0); ++cycle) {
    p.tree.step();
    p.ode.step();
    if (asleep_tree < 0 && p.tree.torso_velocity_m_s(p.a).norm() == 0 &&
        p.tree.robots_solved_by_tree_last_step() == 0) {
      asleep_tree = cycle;
    }
    if (asleep_ode < 0 && p.ode.torso_velocity_m_s(p.b).norm() == 0) asleep_ode = cycle;
  }
  std::printf("figure: asleep after %d steps (ODE alone %d)\n", asleep_tree, asleep_ode);
  EXPECT_GE(asleep_tree, 0);
  EXPECT_EQ(asleep_tree, asleep_ode);
}

}  // namespace
}  // namespace ssl::standin
