// Keyframe interpolation: eased segments from the measured start, joints carried forward.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviors/motion/keyframes.hpp"
#include "behaviors/motion/skill_params.hpp"
#include "behaviors/skills/get_up.hpp"
#include "skills_xml.hpp"

namespace ssl::behaviors {
namespace {

using server_bridge::JointId;

KeyframeSequence two_frames() {
  KeyframeSequence s{"test", {}};
  Keyframe a{0.5, {}};
  a.pose[JointId::kRKnee] = -1.0;
  a.pose[JointId::kNeckYaw] = 0.5;
  Keyframe b{1.0, {}};
  b.pose[JointId::kRKnee] = 0.0;
  s.frames = {a, b};
  return s;
}

TEST(Keyframes, InterpolatesFromTheStartWithEasing) {
  const auto seq = two_frames();
  agent::JointAngles start{};
  KeyframePlayer p;
  p.start(seq, start);
  // Half way through the first segment: cosine easing is exactly half way.
  JointTargets t;
  for (int i = 0; i < 5; ++i) t = p.step(0.05);
  EXPECT_NEAR(*t[JointId::kRKnee], -0.5, 1e-9);
  EXPECT_NEAR(*t[JointId::kNeckYaw], 0.25, 1e-9);
  // Eased: a quarter of the time gives less than a quarter of the way.
  KeyframePlayer q;
  q.start(seq, start);
  t = q.step(0.125);
  EXPECT_LT(std::abs(*t[JointId::kRKnee]), 0.25);
}

TEST(Keyframes, CarriesJointsForwardAndEnds) {
  const auto seq = two_frames();
  agent::JointAngles start{};
  KeyframePlayer p;
  p.start(seq, start);
  JointTargets t;
  for (int i = 0; i < 50; ++i) t = p.step(0.02);  // 1.0 s: half of the second segment
  EXPECT_NEAR(*t[JointId::kRKnee], -0.5, 1e-9);
  EXPECT_NEAR(*t[JointId::kNeckYaw], 0.5, 1e-9) << "not named in frame 2: held";
  EXPECT_EQ(p.frame_index(), 1u);
  EXPECT_FALSE(p.done());
  for (int i = 0; i < 26; ++i) t = p.step(0.02);
  EXPECT_TRUE(p.done());
  EXPECT_NEAR(*t[JointId::kRKnee], 0.0, 1e-9);
}

TEST(Keyframes, MirroringSwapsSidesAndFlipsRolls) {
  JointTargets t;
  t[JointId::kRHipRoll] = -0.2;
  t[JointId::kRKnee] = -1.0;
  t[JointId::kRShoulderYaw] = -0.3;
  const JointTargets m = mirrored(t);
  EXPECT_NEAR(*m[JointId::kLHipRoll], 0.2, 1e-12);
  EXPECT_NEAR(*m[JointId::kLKnee], -1.0, 1e-12);
  EXPECT_NEAR(*m[JointId::kLShoulderYaw], 0.3, 1e-12);
  EXPECT_FALSE(m[JointId::kRKnee].has_value());
}

TEST(SkillParams, ShippedFilesLoadForEveryType) {
  for (int type = 0; type < 5; ++type) {
    const auto& p = default_skill_params(type);
    EXPECT_EQ(p.type, type);
    EXPECT_GE(p.kicks.size(), 2u);
    EXPECT_FALSE(p.get_up_front.frames.empty());
    // The back get-up starts lying straight and still (get_up.hpp); lie_first is optional.
    EXPECT_TRUE(p.get_up_back.lie_first) << type;
    EXPECT_FALSE(p.kicks.front().motion.lie_first);
    EXPECT_EQ(&p.kick_for(2.0), &p.kicks.front());
    EXPECT_EQ(&p.kick_for(12.0), &p.kicks.back());
  }
}

TEST(SkillParams, TheTurnOnTheSpotIsTheWalkingOneUnlessGiven) {
  const std::string kick =
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></kick>)";
  const SkillParams plain = parse_skill_params(testing::skills_xml(kick), "plain.xml");
  EXPECT_DOUBLE_EQ(plain.walk.turn_in_place_rad, plain.walk.max_turn_rad);
  std::string wide = testing::skills_xml(kick);
  wide.replace(wide.find("max_turn_deg=\"10\""), 17, "max_turn_deg=\"10\" turn_in_place_deg=\"30\"");
  EXPECT_NEAR(parse_skill_params(wide, "wide.xml").walk.turn_in_place_rad, 30 * M_PI / 180, 1e-12);
  std::string absurd = testing::skills_xml(kick);
  absurd.replace(absurd.find("max_turn_deg=\"10\""), 17, "max_turn_deg=\"10\" turn_in_place_deg=\"90\"");
  EXPECT_THROW(parse_skill_params(absurd, "absurd.xml"), std::exception);
  // Every type that ships one turns wider on the spot than walking.
  for (int type = 0; type < 5; ++type)
    EXPECT_GE(default_skill_params(type).walk.turn_in_place_rad,
              default_skill_params(type).walk.max_turn_rad);
}

TEST(SkillParams, AMotionMaySayWhenItsLyingStartIsStill) {
  const auto params = [](const std::string& attributes) {
    std::string xml = testing::skills_xml(
        R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07"><frame duration_s="0.2"><joint name="rlj3" deg="1"/></frame></kick>)");
    const std::string open = "<motion name=\"get_up_front\"";
    xml.replace(xml.find(open), open.size(), open + attributes);
    return parse_skill_params(xml, "still.xml");
  };
  const SkillParams plain = params("");
  EXPECT_DOUBLE_EQ(plain.get_up_front.still_rad_s, StillnessWatch::kRate_rad_s);
  EXPECT_EQ(plain.get_up_front.still_cycles, StillnessWatch::kCycles);
  const SkillParams loose = params(R"( lie_first="true" still_rad_s="0.6" still_cycles="3")");
  EXPECT_DOUBLE_EQ(loose.get_up_front.still_rad_s, 0.6);
  EXPECT_EQ(loose.get_up_front.still_cycles, 3);
  EXPECT_EQ(loose.get_up_back.still_cycles, StillnessWatch::kCycles);
  EXPECT_THROW(params(R"( still_rad_s="0")"), std::exception);
  EXPECT_THROW(params(R"( still_cycles="0")"), std::exception);
}

TEST(SkillParams, BadFilesNameTheProblem) {
  const std::string bad_joint = testing::skills_xml(
      R"(<kick name="k" min_distance_m="0" max_distance_m="5" ball_forward_m="0.2" ball_side_m="0.07"><frame duration_s="0.2"><joint name="nope" deg="1"/></frame></kick>)");
  try {
    parse_skill_params(bad_joint, "bad.xml");
    FAIL() << "an unknown joint must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xml:6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_skill_params("<skills type=\"0\"/>", "short.xml"), std::exception);
}

}  // namespace
}  // namespace ssl::behaviors
