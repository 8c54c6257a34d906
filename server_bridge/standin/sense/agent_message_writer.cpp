#include "server_bridge/standin/sense/agent_message_writer.hpp"

#include <numbers>
#include <string_view>

#include "server_bridge/codec/sexp_writer.hpp"

namespace ssl::standin {
namespace {

using server_bridge::Foot;
using server_bridge::JointId;
using server_bridge::Landmark;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The server queries perceptors depth-first through the robot's scene graph (protocol.md 13.6);
// the golden messages show the resulting order: neck joints, the camera, arms right then left,
// then each leg with its foot sensor after the ankle pitch and its toe sensor after the ankle
// roll (type 4: FRP rf after rlj5, rf1 after rlj6).
enum class Item { kJoint, kFoot, kVision };
struct Slot {
  Item item;
  JointId joint{};
  Foot foot{};
};
constexpr Slot joint_slot(JointId j) { return {Item::kJoint, j, {}}; }
constexpr Slot foot_slot(Foot f) { return {Item::kFoot, {}, f}; }

constexpr Slot kOrder[] = {
    joint_slot(JointId::kNeckYaw),       joint_slot(JointId::kNeckPitch),     {Item::kVision, {}, {}},
    joint_slot(JointId::kRShoulderPitch), joint_slot(JointId::kRShoulderYaw), joint_slot(JointId::kRArmRoll),
    joint_slot(JointId::kRElbow),        joint_slot(JointId::kLShoulderPitch), joint_slot(JointId::kLShoulderYaw),
    joint_slot(JointId::kLArmRoll),      joint_slot(JointId::kLElbow),        joint_slot(JointId::kRHipYawPitch),
    joint_slot(JointId::kRHipRoll),      joint_slot(JointId::kRHipPitch),     joint_slot(JointId::kRKnee),
    joint_slot(JointId::kRAnklePitch),   foot_slot(Foot::kRight),             joint_slot(JointId::kRAnkleRoll),
    foot_slot(Foot::kRightToe),          joint_slot(JointId::kRToe),          joint_slot(JointId::kLHipYawPitch),
    joint_slot(JointId::kLHipRoll),      joint_slot(JointId::kLHipPitch),     joint_slot(JointId::kLKnee),
    joint_slot(JointId::kLAnklePitch),   foot_slot(Foot::kLeft),              joint_slot(JointId::kLAnkleRoll),
    foot_slot(Foot::kLeftToe),           joint_slot(JointId::kLToe),
};

// Landmarks in scene-graph order: the left goal's posts, the right goal's (its frame is rotated
// 180 degrees, so its second post comes first), then the corner flags (soccer.rsg, goal.rsg;
// every golden See agrees: "G2R G1R F1R F2R", "G1L G2L F1L F2L", "F1L F1R").
constexpr Landmark kLandmarkOrder[] = {Landmark::kG1L, Landmark::kG2L, Landmark::kG2R, Landmark::kG1R,
                                       Landmark::kF1L, Landmark::kF2L, Landmark::kF1R, Landmark::kF2R};

class Text {
 public:
  explicit Text(std::string& out) : out_(out), numbers_(out) {}

  Text& raw(std::string_view s) {
    out_.append(s);
    return *this;
  }
  // " 1.50", "-0.00" kept: the server prints every float with "%.2f" (protocol.md 2).
  Text& num(double v) {
    numbers_.fixed(v, 2);
    return *this;
  }
  Text& integer(long v) {
    numbers_.integer(v);
    return *this;
  }
  Text& vec(const Eigen::Vector3d& v, double scale = 1.0) { return num(v.x() * scale).num(v.y() * scale).num(v.z() * scale); }
  Text& polar(const server_bridge::Polar& p) {
    return raw("(pol").num(p.distance_m).num(p.horizontal_rad * kRadToDeg).num(p.vertical_rad * kRadToDeg).raw(")");
  }

 private:
  std::string& out_;
  server_bridge::SexpWriter numbers_;
};

void write_game_state(Text& t, const GameStateSense& gs) {
  t.raw("(GS");
  if (gs.unum) t.raw(" (unum").integer(*gs.unum).raw(")");
  if (gs.side != server_bridge::Side::kUnknown) {
    t.raw(gs.side == server_bridge::Side::kLeft ? " (team left)" : " (team right)");
  }
  t.raw(" (sl").integer(gs.score_left).raw(") (sr").integer(gs.score_right).raw(")");
  t.raw(" (t").num(gs.game_time_s).raw(") (pm ").raw(server_bridge::play_mode_name(gs.play_mode)).raw("))");
}

// LabelMessages is true, so every hear starts with the speaker's team (protocol.md 7).
void write_hear(Text& t, const server_bridge::HeardMessage& m) {
  t.raw("(hear ").raw(m.team).num(m.game_time_s);
  if (m.self) {
    t.raw(" self");
  } else {
    t.num(m.direction_rad * kRadToDeg);
  }
  t.raw(" ").raw(m.text).raw(")");
}

void write_player(Text& t, const server_bridge::SeenPlayer& p) {
  t.raw(" (P (team ").raw(p.team).raw(")");
  if (p.unum) t.raw(" (id").integer(*p.unum).raw(")");
  for (std::size_t i = 0; i < server_bridge::kSeenPartCount; ++i) {
    if (!p.parts[i]) continue;
    t.raw(" (").raw(server_bridge::kSeenPartNames[i]).raw(" ").polar(*p.parts[i]).raw(")");
  }
  t.raw(")");
}

// Inside See the server separates the entries with one space: flags and goals, ball, players,
// the ground-truth options, lines (golden see_* messages).
void write_vision(Text& t, const VisionSense& v) {
  t.raw("(See");
  for (Landmark l : kLandmarkOrder) {
    const auto& seen = v.landmarks[static_cast<std::size_t>(l)];
    if (!seen) continue;
    t.raw(" (").raw(server_bridge::kLandmarkNames[static_cast<std::size_t>(l)]).raw(" ").polar(*seen).raw(")");
  }
  if (v.ball) t.raw(" (B ").polar(*v.ball).raw(")");
  for (const auto& p : v.players) write_player(t, p);
  if (v.my_position_m) t.raw(" (mypos").vec(*v.my_position_m).raw(")");
  if (v.my_orientation_rad) t.raw(" (myorien").num(*v.my_orientation_rad * kRadToDeg).raw(")");
  if (v.ball_position_m) t.raw(" (ballpos").vec(*v.ball_position_m).raw(")");
  for (const auto& line : v.lines) t.raw(" (L ").polar(line.a).raw(" ").polar(line.b).raw(")");
  t.raw(")");
}

void write_force(Text& t, Foot foot, const server_bridge::ForceResistance& f) {
  t.raw("(FRP (n ").raw(server_bridge::kFootNames[static_cast<std::size_t>(foot)]).raw(") (c");
  t.vec(f.centre_m).raw(") (f").vec(f.force_n).raw("))");
}

}  // namespace

void write_agent_message(const SenseFrame& frame, std::string& out) {
  out.clear();
  Text t(out);
  t.raw("(time (now").num(frame.time_s).raw("))");
  write_game_state(t, frame.game_state);
  for (const auto& m : frame.heard) write_hear(t, m);
  t.raw("(GYR (n torso) (rt").vec(frame.gyro_rad_s, kRadToDeg).raw("))");
  t.raw("(ACC (n torso) (a").vec(frame.accel_m_s2).raw("))");
  for (const Slot& s : kOrder) {
    switch (s.item) {
      case Item::kJoint: {
        const auto& angle = frame.joint_angle_rad[server_bridge::index_of(s.joint)];
        if (angle) t.raw("(HJ (n ").raw(server_bridge::perceptor_name(s.joint)).raw(") (ax").num(*angle * kRadToDeg).raw("))");
        break;
      }
      case Item::kFoot: {
        const auto& force = frame.force[static_cast<std::size_t>(s.foot)];
        if (force) write_force(t, s.foot, *force);
        break;
      }
      case Item::kVision:
        if (frame.vision) write_vision(t, *frame.vision);
        break;
    }
  }
}

}  // namespace ssl::standin
