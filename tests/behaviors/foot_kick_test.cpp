// Foot-space kicks: the interpolation between frames, the mirroring for the left foot, the
// skills-file form, and the joint targets the walk engine's IK makes of them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "behaviors/motion/foot_kick.hpp"
#include "behaviors/motion/skill_params.hpp"
#include "behaviors/motion/walk_engine.hpp"
#include "server_bridge/robot/robot_model.hpp"
#include "skills_xml.hpp"

namespace ssl::behaviors {
namespace {

std::vector<FootFrame> two_frames() {
  FootFrame shift;
  shift.duration_s = 0.4;
  shift.sway_m = 0.06;
  FootFrame swing = shift;
  swing.duration_s = 0.2;
  swing.forward_m = 0.1;
  swing.side_m = 0.02;
  swing.lift_m = 0.04;
  swing.pitch_rad = 0.1;
  swing.lean_rad = 0.05;
  swing.surge_m = 0.03;
  return {shift, swing};
}

TEST(FootKick, StartsFromTheStandAndEasesIntoEachFrame) {
  const auto frames = two_frames();
  EXPECT_DOUBLE_EQ(total_s(frames), 0.6);
  const FootKickPose start = foot_kick_pose(frames, 0, Leg::kRight);
  EXPECT_DOUBLE_EQ(start.sway_m, 0);
  EXPECT_DOUBLE_EQ(start.right_forward_m, 0);
  // Halfway through a frame the cosine ease is halfway too.
  EXPECT_NEAR(foot_kick_pose(frames, 0.2, Leg::kRight).sway_m, 0.03, 1e-12);
  EXPECT_NEAR(foot_kick_pose(frames, 0.3, Leg::kRight).sway_m * 1.0, 0.06 * (0.5 - 0.5 * std::cos(0.75 * std::numbers::pi)),
              1e-12);
  // The end of the first frame is that frame exactly, then the second is eased into.
  const FootKickPose shifted = foot_kick_pose(frames, 0.4, Leg::kRight);
  EXPECT_NEAR(shifted.sway_m, 0.06, 1e-12);
  EXPECT_NEAR(shifted.right_lift_m, 0, 1e-12);
  const FootKickPose mid = foot_kick_pose(frames, 0.5, Leg::kRight);
  EXPECT_NEAR(mid.right_forward_m, 0.05, 1e-12);
  EXPECT_NEAR(mid.right_lift_m, 0.02, 1e-12);
  EXPECT_NEAR(mid.sway_m, 0.06, 1e-12);
  // Past the end: the last frame is held.
  const FootKickPose end = foot_kick_pose(frames, 5, Leg::kRight);
  EXPECT_NEAR(end.right_forward_m, 0.1, 1e-12);
  EXPECT_NEAR(end.right_left_m, -0.02, 1e-12) << "outward for the right foot is to the right";
  EXPECT_NEAR(end.right_pitch_rad, 0.1, 1e-12);
  EXPECT_NEAR(end.lean_rad, 0.05, 1e-12);
  EXPECT_NEAR(end.left_forward_m, -0.03, 1e-12) << "a surge moves the torso ahead of the support foot";
  EXPECT_NEAR(mid.left_forward_m, -0.015, 1e-12);
  EXPECT_DOUBLE_EQ(end.left_lift_m, 0);
}

TEST(FootKick, TheLeftFootKickMirrorsTheRightOne) {
  const auto frames = two_frames();
  for (double t : {0.1, 0.45, 0.6}) {
    const FootKickPose r = foot_kick_pose(frames, t, Leg::kRight);
    const FootKickPose l = foot_kick_pose(frames, t, Leg::kLeft);
    EXPECT_DOUBLE_EQ(l.left_forward_m, r.right_forward_m);
    EXPECT_DOUBLE_EQ(l.left_left_m, -r.right_left_m);
    EXPECT_DOUBLE_EQ(l.left_lift_m, r.right_lift_m);
    EXPECT_DOUBLE_EQ(l.left_pitch_rad, r.right_pitch_rad);
    EXPECT_DOUBLE_EQ(l.sway_m, -r.sway_m) << "the torso goes over the other foot";
    EXPECT_DOUBLE_EQ(l.lean_rad, r.lean_rad);
    EXPECT_DOUBLE_EQ(l.right_forward_m, r.left_forward_m) << "the surge over the other foot";
    EXPECT_DOUBLE_EQ(l.right_lift_m, 0);
  }
}

// The IK puts the feet where the pose says: the kicking foot raised and ahead of the support
// foot by the frame's numbers, the support foot flat, on every type.
TEST(FootKick, WalkEngineFootPosePlacesTheKickingFoot) {
  for (int type = 0; type < 5; ++type) {
    const agent::ForwardKinematics fk(server_bridge::nao_model(type));
    const SkillParams& params = default_skill_params(type);
    WalkEngine engine(fk, params);
    const agent::TorsoTilt level{};
    auto feet = [&](const JointTargets& t) {
      agent::JointAngles q{};
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = t.angle_rad[i].value_or(0.0);
      const auto poses = fk.compute(q);
      return std::pair{poses[fk.left_foot_body()], poses[fk.right_foot_body()]};
    };
    const auto [stand_l, stand_r] = feet(engine.stand_pose(level));
    FootFrame f;
    f.forward_m = 0.06;
    f.lift_m = 0.04;
    f.sway_m = 0.04;
    FootKickPose p = foot_kick_pose({f}, 1.0, Leg::kRight);
    JointTargets t;
    for (int i = 0; i < 10; ++i) t = engine.foot_pose(p, level);  // the IK warm-starts from the last cycle
    const auto [l, r] = feet(t);
    // Relative to the support foot (torso frame: x right, y forward, z up).
    const Eigen::Vector3d rel = r.translation() - l.translation();
    const Eigen::Vector3d stand_rel = stand_r.translation() - stand_l.translation();
    EXPECT_NEAR(rel.y() - stand_rel.y(), 0.06, 2e-3) << "type " << type;
    EXPECT_NEAR(rel.z() - stand_rel.z(), 0.04, 2e-3) << "type " << type;
    EXPECT_NEAR(rel.x() - stand_rel.x(), 0, 2e-3) << "type " << type;
    // The support foot moved right under the torso by the sway, and stays flat.
    EXPECT_NEAR(l.translation().x() - stand_l.translation().x(), 0.04, 2e-3) << "type " << type;
    EXPECT_LT(Eigen::AngleAxisd(l.linear() * stand_l.linear().transpose()).angle(), 1e-2) << "type " << type;

    // A surge carries the torso, and the kicking foot's place with it, ahead of the support foot.
    f.surge_m = 0.03;
    p = foot_kick_pose({f}, 1.0, Leg::kRight);
    for (int i = 0; i < 10; ++i) t = engine.foot_pose(p, level);
    const auto [sl, sr] = feet(t);
    EXPECT_NEAR(sl.translation().y() - l.translation().y(), -0.03, 2e-3) << "type " << type;
    EXPECT_NEAR(sr.translation().y() - r.translation().y(), 0, 2e-3) << "type " << type;
  }
}

using testing::skills_xml;

TEST(FootKick, SkillsFilesCarryFootFramesAndRefuseBadOnes) {
  const std::string good = skills_xml(
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07">
<foot duration_s="0.5" sway_m="0.06" forward_m="0" side_m="0" lift_m="0" pitch_deg="0" lean_deg="0"/>
<foot duration_s="0.1" sway_m="0.06" forward_m="0.15" side_m="0.01" lift_m="0.04" pitch_deg="10" lean_deg="-5" surge_m="0.02"/>
</kick>)");
  const SkillParams p = parse_skill_params(good, "good.xml");
  ASSERT_EQ(p.kicks.size(), 1u);
  ASSERT_EQ(p.kicks[0].foot_frames.size(), 2u);
  EXPECT_TRUE(p.kicks[0].motion.frames.empty());
  EXPECT_DOUBLE_EQ(p.kicks[0].foot_frames[1].forward_m, 0.15);
  EXPECT_NEAR(p.kicks[0].foot_frames[1].pitch_rad, 10 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(p.kicks[0].foot_frames[1].lean_rad, -5 * std::numbers::pi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(p.kicks[0].foot_frames[1].surge_m, 0.02);
  EXPECT_DOUBLE_EQ(p.kicks[0].foot_frames[0].surge_m, 0) << "no surge unless a frame gives one";

  const std::string too_far = skills_xml(
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07">
<foot duration_s="0.5" sway_m="0.5" forward_m="0" side_m="0" lift_m="0" pitch_deg="0" lean_deg="0"/>
</kick>)");
  try {
    parse_skill_params(too_far, "far.xml");
    FAIL() << "a sway of 0.5 m must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("far.xml:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sway_m"), std::string::npos) << e.what();
  }
  // One kind of frame per kick.
  const std::string mixed = skills_xml(
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07">
<frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame>
<foot duration_s="0.5" sway_m="0.05" forward_m="0" side_m="0" lift_m="0" pitch_deg="0" lean_deg="0"/>
</kick>)");
  EXPECT_THROW(parse_skill_params(mixed, "mixed.xml"), std::exception);
}

}  // namespace
}  // namespace ssl::behaviors
