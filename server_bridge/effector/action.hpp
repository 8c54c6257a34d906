#pragma once
// What an agent sends in one cycle (protocol.md section 6), as a value; encode_action() turns it
// into the one message of that cycle. Units are SI: the beam angle is converted to degrees and
// joint velocities clamped to the robot model's limits only here.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "core/expected.hpp"
#include "server_bridge/robot/joint_id.hpp"
#include "server_bridge/robot/robot_model.hpp"

namespace ssl::server_bridge {

inline constexpr std::string_view kNaoSceneFile = "rsg/agent/nao/nao_hetero.rsg";
inline constexpr std::size_t kMaxSayLength = 20;

struct InitRequest {
  int unum = 0;  // 0: the server picks the lowest free number
  std::string team;
};

struct BeamRequest {
  double x_m = 0;  // own-team frame: +x toward the opponent goal
  double y_m = 0;
  double rotation_rad = 0;  // 0 faces the opponent goal, counter-clockwise positive
};

struct Action {
  std::optional<int> scene_type;  // NAO hetero type 0-4
  std::optional<InitRequest> init;
  std::optional<BeamRequest> beam;
  std::array<std::optional<double>, kJointCount> joint_velocity_rad_s;
  std::optional<std::string> say;
  bool pass = false;
};

struct EncodeReport {
  int clamped_joints = 0;  // velocities beyond the joint's max speed, sent at the limit
};

// Why a say text would be dropped by the server (protocol.md 7: at most 20 characters, printable
// ASCII without space and parentheses); nullopt when it is valid.
std::optional<std::string> say_error(std::string_view text);

// Appends the message for `action` to `out` (cleared first), with `(syn)` last in sync mode.
// `model` gives the joints and their speed limits; errors (a say the server would drop, a team
// name it cannot parse, a non-finite number, a joint the type lacks, a type outside 0-4) leave
// `out` empty and say what was wrong.
core::Expected<EncodeReport, std::string> encode_action(const Action& action, const RobotModel& model, bool sync,
                                                        std::string& out);

}  // namespace ssl::server_bridge
