// The walk engine's blend between the slow and the fast gait: bounded per step, following the
// forward speed asked for, and back to the slow gait (and its stand) when stopping.
#include <gtest/gtest.h>

#include "behaviors/motion/walk_engine.hpp"
#include "server_bridge/robot/robot_model.hpp"

namespace ssl::behaviors {
namespace {

TEST(WalkEngine, BlendsIntoTheFastGaitABoundedAmountPerStep) {
  const SkillParams& params = default_skill_params(0);
  ASSERT_TRUE(params.fast_walk.enabled) << "type 0 ships a fast gait";
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  const agent::TorsoTilt level{};
  const WalkCommand full{engine.max_speed().forward_m_s, 0, 0};
  EXPECT_GT(engine.max_speed().forward_m_s, engine.precise_speed().forward_m_s);

  double last = 0;
  int steps = 0;
  for (int i = 0; i < 200; ++i) {
    engine.step(full, 0.02, level);
    if (engine.blend() != last) {
      EXPECT_LE(engine.blend() - last, params.fast_walk.blend_per_step + 1e-9);
      last = engine.blend();
      ++steps;
    }
  }
  EXPECT_DOUBLE_EQ(engine.blend(), 1.0) << "full speed walks in the fast gait";
  EXPECT_GE(steps, static_cast<int>(1.0 / params.fast_walk.blend_per_step)) << "reached over several steps";

  // Within the slow gait's own speed range the slow gait walks.
  WalkEngine slow(fk, params);
  for (int i = 0; i < 200; ++i) slow.step({0.5 * slow.precise_speed().forward_m_s, 0, 0}, 0.02, level);
  EXPECT_DOUBLE_EQ(slow.blend(), 0.0);

  // A stop from full speed walks out the steps and ends in the slow gait's stand.
  for (int i = 0; i < 300 && !engine.at_rest(); ++i) engine.step({}, 0.02, level);
  EXPECT_TRUE(engine.at_rest());
  EXPECT_DOUBLE_EQ(engine.blend(), 0.0);
}

// The hip yaw-pitch joints a gait asks for over two seconds of a command: how far it opens a
// foot to turn.
double widest_hip_yaw(const WalkCommand& c) {
  const SkillParams& params = default_skill_params(0);
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  WalkEngine engine(fk, params);
  double widest = 0;
  for (int i = 0; i < 100; ++i) {
    const JointTargets t = engine.step(c, 0.02, agent::TorsoTilt{});
    for (auto j : {server_bridge::JointId::kLHipYawPitch, server_bridge::JointId::kRHipYawPitch})
      widest = std::max(widest, std::abs(t[j].value_or(0.0)));
  }
  return widest;
}

TEST(WalkEngine, TurnsFurtherPerStepOnTheSpotThanWalking) {
  const SkillParams& params = default_skill_params(0);
  ASSERT_GT(params.walk.turn_in_place_rad, params.walk.max_turn_rad)
      << "type 0 ships a wider turn on the spot";
  const agent::ForwardKinematics fk(server_bridge::nao_model(0));
  const WalkEngine engine(fk, params);
  EXPECT_GT(engine.max_speed().turn_rad_s, engine.walking_turn_rad_s());
  const double on_the_spot = widest_hip_yaw({0, 0, engine.max_speed().turn_rad_s});
  const double walking =
      widest_hip_yaw({engine.precise_speed().forward_m_s, 0, engine.max_speed().turn_rad_s});
  EXPECT_GT(on_the_spot, 1.5 * walking);
}

}  // namespace
}  // namespace ssl::behaviors
