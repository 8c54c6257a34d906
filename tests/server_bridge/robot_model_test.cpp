#include "server_bridge/robot/robot_model.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "core/config/config_error.hpp"

namespace ssl::server_bridge {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(RobotModel, AllFiveTypesLoadWithTheSheetsMass) {
  for (int t = 0; t < kNaoTypeCount; ++t) {
    const RobotModel& m = nao_model(t);
    EXPECT_EQ(m.type, t);
    EXPECT_NEAR(m.total_mass_kg(), 4.6071, 1e-4) << t;  // protocol.md 13.4: type 4 is the same
    EXPECT_EQ(m.joints.size(), t == 4 ? 24u : 22u);
    EXPECT_EQ(m.bodies[static_cast<std::size_t>(m.camera_body)].name, "head");
    EXPECT_EQ(m.touch_sensors.size(), t == 4 ? 4u : 2u);
  }
  EXPECT_THROW(nao_model(5), std::out_of_range);
}

TEST(RobotModel, JointLimitsAndAxes) {
  const RobotModel& m = nao_model(0);
  const JointModel* l_shoulder_yaw = m.joint(JointId::kLShoulderYaw);
  EXPECT_NEAR(l_shoulder_yaw->min_rad, -1 * kDeg, 1e-12);
  EXPECT_NEAR(l_shoulder_yaw->max_rad, 95 * kDeg, 1e-12);
  const JointModel* r_hip_roll = m.joint(JointId::kRHipRoll);
  EXPECT_NEAR(r_hip_roll->min_rad, -45 * kDeg, 1e-12);
  const JointModel* l_hip_yaw = m.joint(JointId::kLHipYawPitch);
  EXPECT_NEAR(l_hip_yaw->axis.norm(), 1.0, 1e-12);
  EXPECT_LT(l_hip_yaw->axis.z(), 0);
  EXPECT_GT(m.joint(JointId::kRHipYawPitch)->axis.z(), 0);
  EXPECT_FALSE(m.has_joint(JointId::kLToe));
  EXPECT_NEAR(m.joint(JointId::kRKnee)->anchor_m.z(), -0.235, 1e-12);
  EXPECT_NEAR(m.joint(JointId::kRAnkleRoll)->anchor_m.z(), -0.340, 1e-12);
}

TEST(RobotModel, TypeDifferences) {
  EXPECT_NEAR(nao_model(2).joint(JointId::kLAnklePitch)->max_speed_rad_s, 8.80667, 1e-9);
  EXPECT_NEAR(nao_model(2).joint(JointId::kLAnkleRoll)->max_speed_rad_s, 3.47234, 1e-9);
  EXPECT_NEAR(nao_model(0).joint(JointId::kLAnkleRoll)->max_speed_rad_s, 6.13954, 1e-9);
  // Leg segment lengths (protocol.md 6.4): hip to knee, knee to ankle.
  for (auto [type, thigh, shank] : {std::tuple{0, 0.12, 0.10}, {1, 0.13832, 0.11832}, {3, 0.147868424, 0.127868424}}) {
    const RobotModel& m = nao_model(type);
    EXPECT_NEAR(m.joint(JointId::kRHipPitch)->anchor_m.z() - m.joint(JointId::kRKnee)->anchor_m.z(), thigh, 1e-9);
    EXPECT_NEAR(m.joint(JointId::kRKnee)->anchor_m.z() - m.joint(JointId::kRAnklePitch)->anchor_m.z(), shank, 1e-9);
  }
  EXPECT_NEAR(nao_model(3).joint(JointId::kRHipPitch)->anchor_m.x(), 0.072954143, 1e-12);
  // Type 4: toe joint anchor and the ankle-roll quirk 1.78 cm behind the ankle pitch.
  const RobotModel& t4 = nao_model(4);
  EXPECT_NEAR(t4.joint(JointId::kRToe)->anchor_m.y(), 0.069482, 1e-6);
  EXPECT_NEAR(t4.joint(JointId::kRToe)->anchor_m.z(), -0.385, 1e-9);
  EXPECT_NEAR(t4.joint(JointId::kRAnkleRoll)->anchor_m.y() - t4.joint(JointId::kRAnklePitch)->anchor_m.y(),
              -0.017758828, 1e-9);
  // The sole sits at -0.385 below the torso centre for types 0, 2 and 4.
  for (int type : {0, 2, 4}) {
    const auto& foot = nao_model(type).bodies[static_cast<std::size_t>(nao_model(type).body_index("lfoot"))];
    EXPECT_NEAR(foot.centre_m.z() - foot.box_size_m.z() / 2, -0.385, 1e-9);
  }
}

TEST(RobotModel, BadFilesAreRefusedWithFileAndLine) {
  const std::string head = "<robot name=\"x\" type=\"0\" spawn_torso_z=\"1.5\">\n";
  const std::string torso =
      "<body name=\"torso\" mass=\"1\" shape=\"box\" sx=\"1\" sy=\"1\" sz=\"1\" x=\"0\" y=\"0\" z=\"0\" collider=\"robot\"/>\n";
  const std::string neck =
      "<body name=\"neck\" parent=\"torso\" mass=\"1\" shape=\"sphere\" radius=\"0.1\" x=\"0\" y=\"0\" z=\"0\" "
      "collider=\"none\"/>\n";
  auto joint = [](const std::string& perceptor, const std::string& effector) {
    return "<joint perceptor=\"" + perceptor + "\" effector=\"" + effector +
           "\" parent=\"torso\" child=\"neck\" x=\"0\" y=\"0\" z=\"0\" ax=\"0\" ay=\"0\" az=\"1\" min_deg=\"-1\" "
           "max_deg=\"1\" max_speed_rad_s=\"1\"/>\n";
  };
  const std::string tail = "<camera body=\"neck\"/>\n</robot>\n";
  EXPECT_NO_THROW(parse_robot_model(head + torso + neck + joint("hj1", "he1") + tail, "ok.xml"));
  auto expect_error = [](const std::string& xml, int line, const std::string& text) {
    try {
      parse_robot_model(xml, "bad.xml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::ConfigError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expect_error(head + torso + neck + joint("zz1", "he1") + tail, 4, "unknown joint perceptor 'zz1'");
  expect_error(head + torso + neck + joint("hj1", "he2") + tail, 4, "does not belong to perceptor 'hj1'");
  expect_error(head + torso + neck + joint("hj1", "he1") + joint("hj1", "he1") + tail, 5, "duplicate joint 'hj1'");
  expect_error(head + torso + neck + tail, 4, "Expected is ( joint )");
  expect_error(head + torso + torso + neck + joint("hj1", "he1") + tail, 3, "duplicate body 'torso'");

  // Self-collision lists: optional (files without them still load), on boxes with colliders only.
  const std::string box_neck =
      "<body name=\"neck\" parent=\"torso\" mass=\"1\" shape=\"box\" sx=\"1\" sy=\"1\" sz=\"1\" x=\"0\" "
      "y=\"0\" z=\"0\" collider=\"robot\" ";
  EXPECT_NO_THROW(parse_robot_model(
      head + torso + box_neck + "not_collide_with=\"torso\" freeze_effectors=\"he1\"/>\n" + joint("hj1", "he1") + tail,
      "ok.xml"));
  expect_error(head + torso + box_neck + "not_collide_with=\"head\"/>\n" + joint("hj1", "he1") + tail, 3,
               "not_collide_with body 'head' is not defined above 'neck'");
  expect_error(head + torso + box_neck + "freeze_effectors=\"he2\"/>\n" + joint("hj1", "he1") + tail, 3,
               "freeze effector 'he2' is not a joint of this robot");
  const std::string sphere_neck = neck.substr(0, neck.size() - 3) + " freeze_effectors=\"he1\"/>\n";
  expect_error(head + torso + sphere_neck + joint("hj1", "he1") + tail, 3, "not a box with a collider");
}

// protocol.md 13.4 and 13.7 (naoarm.rsg, naoleg.rsg, naolegtoe.rsg).
TEST(RobotModel, SelfCollisionListsAsTheRsg) {
  using enum JointId;
  for (int type = 0; type < kNaoTypeCount; ++type) {
    const RobotModel& m = nao_model(type);
    auto body = [&](const char* name) -> const BodyModel& { return m.bodies[static_cast<std::size_t>(m.body_index(name))]; };
    auto idx = [&](const char* name) { return m.body_index(name); };
    EXPECT_EQ(body("rthigh").not_collide_with, std::vector<int>{idx("torso")});
    EXPECT_EQ(body("lshank").not_collide_with, std::vector<int>{idx("lthigh")});
    EXPECT_EQ(body("rfoot").not_collide_with, std::vector<int>{idx("rshank")});
    EXPECT_TRUE(body("torso").not_collide_with.empty());
    EXPECT_TRUE(body("torso").freeze_joints.empty());
    EXPECT_TRUE(body("rupperarm").not_collide_with.empty());
    const std::vector<JointId> rarm{kRShoulderPitch, kRShoulderYaw, kRArmRoll, kRElbow};
    EXPECT_EQ(body("rupperarm").freeze_joints, rarm);
    EXPECT_EQ(body("rlowerarm").freeze_joints, rarm);
    std::vector<JointId> lleg{kLHipYawPitch, kLHipRoll, kLHipPitch, kLKnee, kLAnklePitch, kLAnkleRoll};
    if (type == 4) lleg.push_back(kLToe);
    for (const char* part : {"lthigh", "lshank", "lfoot"}) EXPECT_EQ(body(part).freeze_joints, lleg) << part;
    if (type == 4) {
      EXPECT_EQ(body("ltoe").not_collide_with, std::vector<int>{idx("lfoot")});
      EXPECT_EQ(body("ltoe").freeze_joints, lleg);
    }
  }
}

}  // namespace
}  // namespace ssl::server_bridge
