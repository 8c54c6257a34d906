#include "server_bridge/effector/action.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ssl::server_bridge {
namespace {

std::string encode(const Action& a, int type = 0, bool sync = false) {
  std::string out;
  auto r = encode_action(a, nao_model(type), sync, out);
  EXPECT_TRUE(r) << r.error();
  return out;
}

TEST(Action, HandshakeBytesAsTheSheetGivesThem) {
  Action scene;
  scene.scene_type = 0;
  EXPECT_EQ(encode(scene, 0, true), "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)");
  Action init;
  init.init = InitRequest{0, "TeamA"};
  EXPECT_EQ(encode(init), "(init (unum 0)(teamname TeamA))");
  Action beam;
  beam.beam = BeamRequest{-2.0, 0.0, std::numbers::pi / 2};
  EXPECT_EQ(encode(beam), "(beam -2.0 0.0 90.0)");
}

TEST(Action, JointVelocitiesInRadPerSecondClampedToTheModel) {
  Action a;
  a.joint_velocity_rad_s[index_of(JointId::kNeckYaw)] = 1.0;
  a.joint_velocity_rad_s[index_of(JointId::kLHipPitch)] = 100.0;
  a.joint_velocity_rad_s[index_of(JointId::kRAnkleRoll)] = -10.0;
  std::string out;
  auto r = encode_action(a, nao_model(2), true, out);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->clamped_joints, 2);
  // Type 2's ankle roll is slow (3.47234 rad/s); the hip uses the common 6.13954.
  EXPECT_EQ(out, "(he1 1.0)(rle6 -3.4723)(lle3 6.1395)(syn)");
}

TEST(Action, ToeJointOnlyOnType4) {
  Action a;
  a.joint_velocity_rad_s[index_of(JointId::kLToe)] = 0.5;
  EXPECT_EQ(encode(a, 4), "(lle7 0.5)");
  std::string out;
  auto r = encode_action(a, nao_model(0), false, out);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("has no joint lle7"), std::string::npos);
  EXPECT_TRUE(out.empty());
}

TEST(Action, SayPassAndOrder) {
  Action a;
  a.say = "ab12_x.y:z";
  a.pass = true;
  a.joint_velocity_rad_s[index_of(JointId::kNeckPitch)] = -0.25;
  EXPECT_EQ(encode(a, 0, true), "(he2 -0.25)(say ab12_x.y:z)(pass)(syn)");
}

TEST(Action, SayValidation) {
  EXPECT_FALSE(say_error("12345678901234567890"));
  EXPECT_NE(say_error("123456789012345678901")->find("21 characters is over the limit of 20"), std::string::npos);
  EXPECT_NE(say_error("a b")->find("space"), std::string::npos);
  EXPECT_NE(say_error("a(b")->find("parenthesis"), std::string::npos);
  EXPECT_NE(say_error("caf\xc3\xa9")->find("byte 195"), std::string::npos);
  EXPECT_TRUE(say_error(""));
  Action a;
  a.say = "too long for the server";
  std::string out;
  EXPECT_FALSE(encode_action(a, nao_model(0), false, out));
}

TEST(Action, RejectsWhatTheServerCannotTake) {
  std::string out;
  Action nan_joint;
  nan_joint.joint_velocity_rad_s[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(encode_action(nan_joint, nao_model(0), false, out));
  Action bad_team;
  bad_team.init = InitRequest{1, "Team A"};
  EXPECT_FALSE(encode_action(bad_team, nao_model(0), false, out));
  Action bad_type;
  bad_type.scene_type = 5;
  EXPECT_FALSE(encode_action(bad_type, nao_model(0), false, out));
  Action bad_beam;
  bad_beam.beam = BeamRequest{std::numeric_limits<double>::infinity(), 0, 0};
  EXPECT_FALSE(encode_action(bad_beam, nao_model(0), false, out));
  Action bad_unum;
  bad_unum.init = InitRequest{12, "A"};
  EXPECT_FALSE(encode_action(bad_unum, nao_model(0), false, out));
}

}  // namespace
}  // namespace ssl::server_bridge
