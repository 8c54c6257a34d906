// The get-up's lying phase (the posture it starts from, when the torso counts as still, when
// the phase ends) and the stand held after its motion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "behaviors/skills/get_up.hpp"

namespace ssl::behaviors {
namespace {

agent::TorsoTilt tilted(double angle_rad) {
  agent::TorsoTilt t;
  t.up = Eigen::Vector3d(0, std::sin(angle_rad), std::cos(angle_rad));
  return t;
}

TEST(StillnessWatch, StillOnlyAfterEnoughQuietCycles) {
  StillnessWatch w;
  // Lying on the back: the up axis, seen from the torso, no longer turns.
  for (int i = 0; i < StillnessWatch::kCycles; ++i) EXPECT_FALSE(w.update(tilted(1.5), 0.02)) << i;
  EXPECT_TRUE(w.update(tilted(1.5), 0.02));
  // A rock of 0.5 rad/s starts the count again.
  EXPECT_FALSE(w.update(tilted(1.5 + 0.5 * 0.02), 0.02));
  for (int i = 1; i < StillnessWatch::kCycles; ++i) EXPECT_FALSE(w.update(tilted(1.51), 0.02));
  EXPECT_TRUE(w.update(tilted(1.51), 0.02));
  // Slower than the threshold counts as still.
  StillnessWatch slow;
  bool still = false;
  for (int i = 0; i <= StillnessWatch::kCycles; ++i) still = slow.update(tilted(1.0 + 0.1 * 0.02 * i), 0.02);
  EXPECT_TRUE(still);
  w.reset();
  EXPECT_FALSE(w.update(tilted(1.5), 0.02));
}

TEST(LyingPhase, EndsWhenStraightAndStillButNotBeforeItsShortestNorAfterItsLongestTime) {
  agent::JointAngles straight{};
  const JointTargets pose = lying_pose();
  for (std::size_t i = 0; i < straight.size(); ++i) straight[i] = *pose.angle_rad[i];
  // Straight and still from the first cycle: over at the shortest time, not before (within the
  // cycle that summing 0.02 s steps may take to reach it).
  LyingPhase quick;
  int cycles = 1;
  while (!quick.done(tilted(1.5), straight, 0.02)) ++cycles;
  EXPECT_GE(cycles * 0.02, LyingPhase::kMin_s - 1e-9);
  EXPECT_LE(cycles * 0.02, LyingPhase::kMin_s + 0.02 + 1e-9);
  // A leg that never straightens: over at the longest time.
  agent::JointAngles bent = straight;
  bent[server_bridge::index_of(JointId::kRKnee)] = -0.5;
  LyingPhase slow;
  cycles = 1;
  while (!slow.done(tilted(1.5), bent, 0.02)) ++cycles;
  EXPECT_GE(cycles * 0.02, LyingPhase::kMax_s - 1e-9);
  EXPECT_LE(cycles * 0.02, LyingPhase::kMax_s + 0.02 + 1e-9);
  // reset() starts the clock again.
  slow.reset(KeyframeSequence{});
  EXPECT_FALSE(slow.done(tilted(1.5), straight, 0.02));
}

TEST(SettlePhase, EndsWhenStillButNotBeforeItsShortestNorAfterItsLongestTime) {
  SettlePhase still;
  still.reset();
  int cycles = 1;
  while (!still.done(tilted(0.05), 0.02)) ++cycles;
  EXPECT_NEAR(cycles * 0.02, SettlePhase::kMin_s, 0.021);
  // Swaying at 0.5 rad/s: held to the longest time, then judged anyway.
  SettlePhase sway;
  sway.reset();
  cycles = 1;
  while (!sway.done(tilted(0.5 * 0.02 * (cycles % 2)), 0.02)) ++cycles;
  EXPECT_NEAR(cycles * 0.02, SettlePhase::kMax_s, 0.021);
  EXPECT_NEAR(sway.elapsed_s(), cycles * 0.02, 1e-9);
  sway.reset();
  EXPECT_FALSE(sway.done(tilted(0.05), 0.02));
  EXPECT_DOUBLE_EQ(sway.elapsed_s(), 0.02);
}

TEST(LyingPhase, StillnessIsTheMotionsOwn) {
  agent::JointAngles straight{};
  const JointTargets pose = lying_pose();
  for (std::size_t i = 0; i < straight.size(); ++i) straight[i] = *pose.angle_rad[i];
  // Straight, the torso rocking at 0.5 rad/s: never still by the default (0.3 rad/s), so the
  // phase runs to its longest; a motion that takes 0.6 rad/s for 3 cycles as still starts at
  // the shortest time.
  auto cycles_until_done = [&](const KeyframeSequence& motion) {
    LyingPhase phase;
    phase.reset(motion);
    int cycles = 1;
    while (!phase.done(tilted(1.0 + 0.5 * 0.02 * cycles), straight, 0.02)) ++cycles;
    return cycles;
  };
  EXPECT_NEAR(cycles_until_done(KeyframeSequence{}) * 0.02, LyingPhase::kMax_s, 0.021);
  KeyframeSequence loose;
  loose.still_rad_s = 0.6;
  loose.still_cycles = 3;
  EXPECT_NEAR(cycles_until_done(loose) * 0.02, LyingPhase::kMin_s, 0.021);
  // Three quiet cycles are not enough where five are asked for, even at 0.6 rad/s.
  StillnessWatch five(0.6, 5);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(five.update(tilted(1.5), 0.02));
  EXPECT_FALSE(five.update(tilted(1.5), 0.02));
  EXPECT_TRUE(five.update(tilted(1.5), 0.02));
}

TEST(GetUp, LiesStraightWithTheArmsAlongTheBody) {
  const JointTargets t = lying_pose();
  for (std::size_t i = 0; i < t.angle_rad.size(); ++i) ASSERT_TRUE(t.angle_rad[i].has_value()) << i;
  EXPECT_DOUBLE_EQ(*t[JointId::kRShoulderPitch], -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(*t[JointId::kLShoulderPitch], -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(*t[JointId::kRKnee], 0.0);
  EXPECT_DOUBLE_EQ(*t[JointId::kLHipPitch], 0.0);
  agent::JointAngles joints{};
  joints[server_bridge::index_of(JointId::kRShoulderPitch)] = -std::numbers::pi / 2;
  joints[server_bridge::index_of(JointId::kLShoulderPitch)] = -std::numbers::pi / 2 + 0.05;
  joints[server_bridge::index_of(JointId::kNeckYaw)] = 1.0;  // the head does not count
  EXPECT_TRUE(in_lying_pose(joints));
  joints[server_bridge::index_of(JointId::kRKnee)] = -0.3;  // a leg still straightening
  EXPECT_FALSE(in_lying_pose(joints));
}

}  // namespace
}  // namespace ssl::behaviors
