// Message-format conformance: every golden agent message captured from the real server, decoded
// by the client's decoder and written back by the stand-in's writer, comes out byte for byte.
#include "server_bridge/standin/sense/agent_message_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "../golden.hpp"
#include "server_bridge/percept/percept_decoder.hpp"

namespace ssl::standin {
namespace {

using server_bridge::Percept;

SenseFrame frame_from_percept(const Percept& p) {
  SenseFrame f;
  f.time_s = p.time_s.value_or(0);
  if (p.game_state) {
    f.game_state.unum = p.game_state->unum;
    f.game_state.side = p.game_state->side;
    f.game_state.score_left = p.game_state->score_left.value_or(0);
    f.game_state.score_right = p.game_state->score_right.value_or(0);
    f.game_state.game_time_s = p.game_state->game_time_s;
    f.game_state.play_mode = p.game_state->play_mode;
  }
  f.heard = p.heard;
  f.gyro_rad_s = p.gyro_rad_s.value_or(Eigen::Vector3d::Zero());
  f.accel_m_s2 = p.accel_m_s2.value_or(Eigen::Vector3d::Zero());
  f.joint_angle_rad = p.joint_angle_rad;
  f.force = p.force;
  if (p.vision) f.vision = *p.vision;
  return f;
}

std::vector<std::string> golden_agent_messages() {
  std::vector<std::string> names;
  const auto dir = std::filesystem::path(SSL_TEST_FIXTURES) / "rcssserver3d-0.7.3/messages";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() != ".sexp" || stem.starts_with("monitor_")) continue;
    names.push_back(stem);
  }
  return names;
}

TEST(AgentMessageWriter, ReproducesEveryGoldenAgentMessageByteForByte) {
  const auto names = golden_agent_messages();
  ASSERT_EQ(names.size(), 19u);  // agent_*, hear_*, see_*, frp_*, fallen_*, stand_*, type4_*
  server_bridge::PerceptDecoder decoder;
  Percept percept;
  std::string written;
  for (const auto& name : names) {
    const std::string golden = server_bridge::testing::golden(name);
    const auto err = decoder.decode(golden, percept);
    ASSERT_FALSE(err) << name << ": " << err->message;
    write_agent_message(frame_from_percept(percept), written);
    EXPECT_EQ(written, golden) << name;
  }
}

TEST(AgentMessageWriter, ConvertsRadiansToDegreesAndKeepsNegativeZero) {
  SenseFrame f;
  f.time_s = 1.0;
  f.joint_angle_rad[0] = std::numbers::pi / 2;
  f.joint_angle_rad[1] = -0.0;
  f.gyro_rad_s = Eigen::Vector3d(std::numbers::pi, -0.0001, 0);
  std::string out;
  write_agent_message(f, out);
  EXPECT_EQ(out,
            "(time (now 1.00))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))(GYR (n torso) (rt 180.00 -0.01 0.00))"
            "(ACC (n torso) (a 0.00 0.00 0.00))(HJ (n hj1) (ax 90.00))(HJ (n hj2) (ax -0.00))");
}

TEST(AgentMessageWriter, WritesUnumAndTeamOnlyWhenGiven) {
  SenseFrame f;
  f.game_state.unum = 7;
  f.game_state.side = server_bridge::Side::kRight;
  f.game_state.score_left = 2;
  f.game_state.play_mode = server_bridge::PlayMode::kGoalLeft;
  std::string out;
  write_agent_message(f, out);
  EXPECT_NE(out.find("(GS (unum 7) (team right) (sl 2) (sr 0) (t 0.00) (pm Goal_Left))"), std::string::npos) << out;
}

}  // namespace
}  // namespace ssl::standin
