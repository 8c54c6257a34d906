#pragma once
// What one server message tells an agent, typed and in SI units (radians, metres, seconds): the
// degree-to-radian conversion happens once, in the decoder. Every field is optional because the
// server sends each perceptor only when it has something (FRP only in contact, See every third
// cycle, unum/team once).
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "server_bridge/percept/play_mode.hpp"
#include "server_bridge/robot/joint_id.hpp"

namespace ssl::server_bridge {

struct GameStatePercept {
  std::optional<int> unum;  // sent once, in the first GS after init: remember it
  Side side = Side::kUnknown;
  std::optional<int> score_left;
  std::optional<int> score_right;
  double game_time_s = 0;
  PlayMode play_mode = PlayMode::kUnknown;
};

// A seen point relative to the camera: distance, horizontal angle (positive to the left) and
// vertical angle (positive up), protocol.md 5.1.
struct Polar {
  double distance_m = 0;
  double horizontal_rad = 0;
  double vertical_rad = 0;
};

// Corner flags and goal posts, by their global names (not mirrored for the right team).
enum class Landmark : std::uint8_t { kF1L, kF2L, kF1R, kF2R, kG1L, kG2L, kG1R, kG2R };
inline constexpr std::size_t kLandmarkCount = 8;
inline constexpr std::array<std::string_view, kLandmarkCount> kLandmarkNames{"F1L", "F2L", "F1R", "F2R",
                                                                              "G1L", "G2L", "G1R", "G2R"};

// Body parts a player is seen by.
enum class SeenPart : std::uint8_t { kHead, kRLowerArm, kLLowerArm, kRFoot, kLFoot };
inline constexpr std::size_t kSeenPartCount = 5;
inline constexpr std::array<std::string_view, kSeenPartCount> kSeenPartNames{"head", "rlowerarm", "llowerarm",
                                                                              "rfoot", "lfoot"};

struct SeenPlayer {
  std::string team;
  std::optional<int> unum;
  std::array<std::optional<Polar>, kSeenPartCount> parts;
};

struct SeenLine {
  Polar a;
  Polar b;
};

struct VisionPercept {
  std::array<std::optional<Polar>, kLandmarkCount> landmarks;
  std::optional<Polar> ball;
  std::vector<SeenPlayer> players;  // includes the robot's own parts (the server does not hide them)
  std::vector<SeenLine> lines;
  // Ground truth, only when the server is configured to send it (never in competition).
  std::optional<Eigen::Vector3d> my_position_m;
  std::optional<double> my_orientation_rad;
  std::optional<Eigen::Vector3d> ball_position_m;

  void clear();
};

struct HeardMessage {
  std::string team;  // the speaker's team label
  double game_time_s = 0;
  bool self = false;
  double direction_rad = 0;  // team-mirrored global frame, not body-relative (protocol.md 7)
  std::string text;
};

struct ForceResistance {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // foot frame
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();   // foot frame
};

// FRP sensors: lf, rf and the toes lf1, rf1 of type 4.
enum class Foot : std::uint8_t { kLeft, kRight, kLeftToe, kRightToe };
inline constexpr std::size_t kFootCount = 4;
inline constexpr std::array<std::string_view, kFootCount> kFootNames{"lf", "rf", "lf1", "rf1"};

// An optional whose storage survives reset(), so a decode loop reuses the vectors inside.
template <class T>
class Reusable {
 public:
  explicit operator bool() const { return present_; }
  bool has_value() const { return present_; }
  T& emplace() {
    value_.clear();
    present_ = true;
    return value_;
  }
  void reset() { present_ = false; }
  T& operator*() { return value_; }
  const T& operator*() const { return value_; }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }

 private:
  T value_{};
  bool present_ = false;
};

struct Percept {
  std::optional<double> time_s;  // server (simulation) time
  std::optional<GameStatePercept> game_state;
  std::optional<Eigen::Vector3d> gyro_rad_s;  // torso frame
  std::optional<Eigen::Vector3d> accel_m_s2;  // torso frame
  std::array<std::optional<double>, kJointCount> joint_angle_rad;
  std::array<std::optional<ForceResistance>, kFootCount> force;  // absent: foot in the air
  Reusable<VisionPercept> vision;
  std::vector<HeardMessage> heard;
  int unknown_perceptors = 0;  // skipped names, for forward compatibility with newer servers
  int unknown_fields = 0;

  // Resets every field; `heard` keeps its capacity.
  void clear();
};

}  // namespace ssl::server_bridge
