#pragma once
// What one agent message asks of the server (protocol.md 6), read by effector name. Several
// messages may arrive in one cycle; each is parsed on arrival and realized at the start of the
// next step.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "server_bridge/robot/joint_id.hpp"

namespace ssl::standin {

struct AgentCommands {
  std::optional<int> scene_type;  // (scene rsg/agent/nao/nao_hetero.rsg T); nao.rsg is type 0
  std::optional<std::pair<int, std::string>> init;  // unum (0: any), team name
  std::optional<std::array<double, 3>> beam;        // x, y, rotation in degrees, own-team frame
  std::vector<std::pair<server_bridge::JointId, double>> joints;  // rad/s, in message order
  std::optional<std::string> say;
  bool pass = false;
  int syn = 0;
  int unknown = 0;  // unknown effectors and malformed arguments, skipped as the real server does
};

// Parses one payload. A payload that is not an S-expression at all gives nullopt and the
// reason; effectors the server does not know are counted, never fatal.
std::optional<AgentCommands> parse_agent_commands(std::string_view payload, std::string* error = nullptr);

}  // namespace ssl::standin
