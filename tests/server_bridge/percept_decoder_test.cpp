#include "server_bridge/percept/percept_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "golden.hpp"

namespace ssl::server_bridge {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Percept decode_golden(const std::string& name) {
  const std::string text = testing::golden(name);
  PerceptDecoder decoder;
  Percept p;
  const auto err = decoder.decode(text, p);
  EXPECT_FALSE(err) << name << ": " << (err ? err->message : "");
  return p;
}

int joints_present(const Percept& p) {
  int n = 0;
  for (const auto& a : p.joint_angle_rad) n += a.has_value();
  return n;
}

int landmarks_present(const VisionPercept& v) {
  int n = 0;
  for (const auto& l : v.landmarks) n += l.has_value();
  return n;
}

TEST(PerceptDecoderGolden, FirstMessageAfterSceneHasNoUnumNoFrpAndSees) {
  const Percept p = decode_golden("agent_after_scene_type0_no_unum");
  EXPECT_DOUBLE_EQ(*p.time_s, 0.48);
  ASSERT_TRUE(p.game_state);
  EXPECT_FALSE(p.game_state->unum);
  EXPECT_EQ(p.game_state->side, Side::kUnknown);
  EXPECT_EQ(p.game_state->play_mode, PlayMode::kBeforeKickOff);
  EXPECT_EQ(*p.game_state->score_left, 0);
  EXPECT_EQ(joints_present(p), 22);
  EXPECT_FALSE(p.joint_angle_rad[index_of(JointId::kLToe)]);
  for (const auto& f : p.force) EXPECT_FALSE(f);  // spawned in the air
  ASSERT_TRUE(p.vision);
  ASSERT_TRUE(p.vision->ball);
  EXPECT_DOUBLE_EQ(p.vision->ball->distance_m, 1.89);
  EXPECT_NEAR(p.vision->ball->vertical_rad, -57.93 * kDeg, 1e-12);
  EXPECT_EQ(p.unknown_perceptors, 0);
}

TEST(PerceptDecoderGolden, Type4HasToeJointsAndToeForceSensors) {
  const Percept p = decode_golden("type4_agent_toes_see");
  EXPECT_EQ(joints_present(p), 24);
  EXPECT_NEAR(*p.joint_angle_rad[index_of(JointId::kRToe)], 0.0, 1e-12);
  ASSERT_TRUE(p.force[static_cast<std::size_t>(Foot::kRight)]);
  ASSERT_TRUE(p.force[static_cast<std::size_t>(Foot::kRightToe)]);
  ASSERT_TRUE(p.force[static_cast<std::size_t>(Foot::kLeftToe)]);
  EXPECT_DOUBLE_EQ(p.force[static_cast<std::size_t>(Foot::kRight)]->force_n.z(), 16.51);
  EXPECT_DOUBLE_EQ(p.force[static_cast<std::size_t>(Foot::kLeftToe)]->force_n.z(), 6.08);
  EXPECT_DOUBLE_EQ(p.force[static_cast<std::size_t>(Foot::kRight)]->centre_m.y(), -0.02);
  ASSERT_TRUE(p.vision);
  EXPECT_EQ(p.vision->players.size(), 4u);
  EXPECT_EQ(p.vision->lines.size(), 17u);
  EXPECT_EQ(landmarks_present(*p.vision), 4);
  const SeenPlayer& self = p.vision->players[3];
  EXPECT_EQ(self.team, "TeamA");
  EXPECT_EQ(self.unum, 3);
  EXPECT_FALSE(self.parts[static_cast<std::size_t>(SeenPart::kHead)]);  // own arms only
  EXPECT_DOUBLE_EQ(self.parts[static_cast<std::size_t>(SeenPart::kRLowerArm)]->distance_m, 0.19);
}

TEST(PerceptDecoderGolden, LeftAgentSeesRightFlagsBallPlayersAndLines) {
  const Percept p = decode_golden("see_left_L1_flags_goals_ball_lines_players");
  ASSERT_TRUE(p.vision);
  const auto& v = *p.vision;
  EXPECT_EQ(landmarks_present(v), 4);
  ASSERT_TRUE(v.landmarks[static_cast<std::size_t>(Landmark::kG2R)]);
  EXPECT_DOUBLE_EQ(v.landmarks[static_cast<std::size_t>(Landmark::kG2R)]->distance_m, 17.05);
  EXPECT_NEAR(v.landmarks[static_cast<std::size_t>(Landmark::kG2R)]->horizontal_rad, -1.14 * kDeg, 1e-12);
  EXPECT_FALSE(v.landmarks[static_cast<std::size_t>(Landmark::kF1L)]);
  EXPECT_DOUBLE_EQ(v.ball->distance_m, 2.05);
  EXPECT_EQ(v.players.size(), 2u);
  EXPECT_EQ(v.players[1].team, "TeamB");
  EXPECT_TRUE(v.players[1].parts[static_cast<std::size_t>(SeenPart::kHead)]);
  EXPECT_EQ(v.lines.size(), 15u);
  EXPECT_FALSE(v.my_position_m);
  EXPECT_EQ(p.force[static_cast<std::size_t>(Foot::kLeft)].has_value() +
                p.force[static_cast<std::size_t>(Foot::kRight)].has_value(),
            2);
}

TEST(PerceptDecoderGolden, RightAgentSeesUnmirroredNames) {
  const Percept p = decode_golden("see_right_R1_flags_not_mirrored");
  const auto& v = *p.vision;
  EXPECT_TRUE(v.landmarks[static_cast<std::size_t>(Landmark::kF1L)]);
  EXPECT_TRUE(v.landmarks[static_cast<std::size_t>(Landmark::kG1L)]);
  EXPECT_FALSE(v.landmarks[static_cast<std::size_t>(Landmark::kF1R)]);
  EXPECT_EQ(v.players.size(), 4u);
}

TEST(PerceptDecoderGolden, UnumAndTeamArriveOnce) {
  const Percept left = decode_golden("agent_gs_unum_team_left");
  EXPECT_EQ(left.game_state->unum, 1);
  EXPECT_EQ(left.game_state->side, Side::kLeft);
  EXPECT_DOUBLE_EQ(left.accel_m_s2->z(), 29.42);  // the init teleport spike
  const Percept right = decode_golden("agent_gs_unum_team_right");
  EXPECT_EQ(right.game_state->side, Side::kRight);
  const Percept after = decode_golden("agent_after_init_cycle1");
  EXPECT_FALSE(after.game_state->unum);
}

TEST(PerceptDecoderGolden, HearSelfTeammateAndOpponent) {
  const Percept self = decode_golden("hear_self_L1");
  ASSERT_EQ(self.heard.size(), 1u);
  EXPECT_TRUE(self.heard[0].self);
  EXPECT_EQ(self.heard[0].team, "TeamA");
  EXPECT_EQ(self.heard[0].text, "hello_from_A1");
  const Percept mate = decode_golden("hear_teammate_L2");
  ASSERT_EQ(mate.heard.size(), 1u);
  EXPECT_FALSE(mate.heard[0].self);
  EXPECT_NEAR(mate.heard[0].direction_rad, -38.02 * kDeg, 1e-12);
  const Percept opp = decode_golden("hear_from_opponent_L1");
  EXPECT_EQ(opp.heard[0].team, "TeamB");
  EXPECT_EQ(opp.heard[0].text, "msg_from_B1");
  EXPECT_NEAR(opp.heard[0].direction_rad, 1.18 * kDeg, 1e-12);
}

TEST(PerceptDecoderGolden, FallenRobot) {
  const Percept p = decode_golden("fallen_robot_L1");
  EXPECT_DOUBLE_EQ(p.game_state->game_time_s, 4.08);
  EXPECT_EQ(p.game_state->play_mode, PlayMode::kPlayOn);
  for (const auto& f : p.force) EXPECT_FALSE(f);
  EXPECT_NEAR(p.gyro_rad_s->x(), -27.34 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(p.accel_m_s2->y(), -7.73);
  EXPECT_NEAR(*p.joint_angle_rad[index_of(JointId::kLHipPitch)], 106.18 * kDeg, 1e-9);
  EXPECT_EQ(p.vision->lines.size(), 8u);
}

TEST(PerceptDecoderGolden, OneFootInTheAir) {
  const Percept p = decode_golden("frp_one_foot_in_air_L2");
  EXPECT_FALSE(p.force[static_cast<std::size_t>(Foot::kLeft)]);
  ASSERT_TRUE(p.force[static_cast<std::size_t>(Foot::kRight)]);
  EXPECT_DOUBLE_EQ(p.force[static_cast<std::size_t>(Foot::kRight)]->force_n.z(), 40.64);
  EXPECT_FALSE(p.vision);
}

TEST(PerceptDecoderGolden, GroundTruthPerceptors) {
  const Percept p = decode_golden("see_groundtruth_mypos_myorien_ballpos");
  const auto& v = *p.vision;
  ASSERT_TRUE(v.my_position_m);
  EXPECT_DOUBLE_EQ(v.my_position_m->x(), -5.0);
  EXPECT_DOUBLE_EQ(v.my_position_m->z(), 0.54);
  EXPECT_DOUBLE_EQ(*v.my_orientation_rad, 0.0);
  EXPECT_DOUBLE_EQ(v.ball_position_m->z(), 0.04);
  const Percept rolling = decode_golden("see_groundtruth_far_agent_ball_rolling");
  EXPECT_DOUBLE_EQ(rolling.vision->ball_position_m->x(), 0.19);
}

TEST(PerceptDecoderGolden, EveryCapturedAgentMessageDecodes) {
  for (const char* name :
       {"agent_after_init_cycle1", "agent_after_scene_type0_no_unum", "agent_after_scene_type4_no_unum",
        "agent_gs_unum_team_left", "agent_gs_unum_team_right", "fallen_robot_L1", "frp_both_feet_L4_type4",
        "frp_one_foot_in_air_L2", "hear_from_opponent_L1", "hear_opponent_R1", "hear_self_L1", "hear_teammate_L2",
        "see_groundtruth_far_agent_ball_rolling", "see_groundtruth_mypos_myorien_ballpos",
        "see_left_L1_flags_goals_ball_lines_players", "see_left_L2_teammate_and_opponent",
        "see_right_R1_flags_not_mirrored", "stand_both_feet_frp_R1", "type4_agent_toes_see"}) {
    const Percept p = decode_golden(name);
    EXPECT_TRUE(p.time_s) << name;
    EXPECT_TRUE(p.game_state) << name;
    EXPECT_TRUE(p.gyro_rad_s && p.accel_m_s2) << name;
    EXPECT_GE(joints_present(p), 22) << name;
    EXPECT_EQ(p.unknown_perceptors, 0) << name;
    EXPECT_EQ(p.unknown_fields, 0) << name;
  }
}

struct Bad {
  const char* label;
  std::string text;
  const char* message;  // empty: must decode, with unknowns counted
};

void PrintTo(const Bad& b, std::ostream* os) { *os << b.label; }

class PerceptDecoderBad : public ::testing::TestWithParam<Bad> {};

TEST_P(PerceptDecoderBad, ErrorOrSkipNeverCrash) {
  PerceptDecoder decoder;
  Percept p;
  const auto err = decoder.decode(GetParam().text, p);
  if (std::string(GetParam().message).empty()) {
    EXPECT_FALSE(err) << err->message;
    EXPECT_GT(p.unknown_perceptors + p.unknown_fields, 0);
  } else {
    ASSERT_TRUE(err);
    EXPECT_NE(err->message.find(GetParam().message), std::string::npos) << err->message;
    EXPECT_LE(err->offset, GetParam().text.size());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, PerceptDecoderBad,
    ::testing::Values(
        Bad{"unbalanced", "(time (now 1.00)", "not closed"},
        Bad{"non_numeric", "(time (now abc))", "'abc' is not a finite number"},
        Bad{"nan", "(HJ (n hj1) (ax nan))", "'nan' is not a finite number"},
        Bad{"inf", "(GYR (n torso) (rt inf 0 0))", "'inf' is not a finite number"},
        Bad{"empty_list", "(time ())", "empty list"},
        Bad{"missing_field", "(HJ (n hj1))", "has no (ax ...)"},
        Bad{"short_vector", "(ACC (n torso) (a 1 2))", "expected 3 numbers"},
        Bad{"duplicate_time", "(time (now 1.00))(time (now 1.02))", "duplicate (time ...)"},
        Bad{"duplicate_joint", "(HJ (n hj1) (ax 1))(HJ (n hj1) (ax 2))", "duplicate (HJ (n hj1)"},
        Bad{"duplicate_see", "(See (B (pol 1 2 3)))(See (B (pol 1 2 3)))", "duplicate (See"},
        Bad{"duplicate_ball", "(See (B (pol 1 2 3)) (B (pol 1 2 3)))", "duplicate ball"},
        Bad{"bad_team", "(GS (team middle) (pm PlayOn))", "team must be left or right"},
        Bad{"gs_without_mode", "(GS (t 1.00))", "has no (pm ...)"},
        Bad{"bad_pol", "(See (B (pol 1 2)))", "expected (pol distance h v)"},
        Bad{"nameless", "((a b))", "perceptor without a name"},
        Bad{"atom_at_top", "hello", "outside of any list"},
        Bad{"unknown_perceptor", "(time (now 1.00))(TCH (n bumper) (val 1))", ""},
        Bad{"unknown_joint", "(HJ (n xj9) (ax 1.00))", ""},
        Bad{"unknown_see_object", "(See (X9 (pol 1 2 3)))", ""},
        Bad{"unknown_gs_field", "(GS (weather sunny) (pm PlayOn))", ""}),
    [](const auto& test_info) { return std::string(test_info.param.label); });

TEST(PerceptDecoder, MegabyteOfGarbage) {
  std::string garbage;
  unsigned x = 12345;
  while (garbage.size() < (1u << 20)) {
    x = x * 1103515245u + 12345u;
    garbage.push_back(static_cast<char>(x >> 16));
  }
  PerceptDecoder decoder;
  Percept p;
  EXPECT_TRUE(decoder.decode(garbage, p));
  // A million opening parentheses must hit the depth limit, not the stack.
  EXPECT_TRUE(decoder.decode(std::string(1u << 20, '('), p));
}

TEST(PerceptDecoder, DecoderIsReusable) {
  PerceptDecoder decoder;
  Percept p;
  ASSERT_FALSE(decoder.decode(testing::golden("hear_self_L1"), p));
  EXPECT_EQ(p.heard.size(), 1u);
  ASSERT_FALSE(decoder.decode(testing::golden("stand_both_feet_frp_R1"), p));
  EXPECT_TRUE(p.heard.empty());
  EXPECT_FALSE(p.vision);
  EXPECT_DOUBLE_EQ(*p.time_s, 7.08);
}

}  // namespace
}  // namespace ssl::server_bridge
