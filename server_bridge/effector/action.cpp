#include "server_bridge/effector/action.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "server_bridge/codec/sexp_writer.hpp"

namespace ssl::server_bridge {
namespace {

bool is_atom_char(char c) { return c > 0x20 && c < 0x7f && c != '(' && c != ')'; }

std::optional<std::string> atom_error(std::string_view text, std::string_view what) {
  if (text.empty()) return std::string(what) + " is empty";
  for (const char c : text) {
    if (!is_atom_char(c)) {
      return std::string(what) + " '" + std::string(text) + "' holds a character the server does not accept (" +
             (c == ' ' ? std::string("space") : c == '(' || c == ')' ? std::string("parenthesis")
                                                                       : "byte " + std::to_string(static_cast<unsigned char>(c))) +
             ")";
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> say_error(std::string_view text) {
  if (text.size() > kMaxSayLength) {
    return "say message of " + std::to_string(text.size()) + " characters is over the limit of " +
           std::to_string(kMaxSayLength);
  }
  return atom_error(text, "say message");
}

core::Expected<EncodeReport, std::string> encode_action(const Action& action, const RobotModel& model, bool sync,
                                                        std::string& out) {
  out.clear();
  auto error = [&out](std::string message) {
    out.clear();
    return core::Unexpected{std::move(message)};
  };
  EncodeReport report;
  SexpWriter w(out);
  if (action.scene_type) {
    if (*action.scene_type < 0 || *action.scene_type >= kNaoTypeCount) {
      return error("robot type " + std::to_string(*action.scene_type) + " is not one of 0-4");
    }
    w.open("scene").atom(kNaoSceneFile).integer(*action.scene_type).close();
  }
  if (action.init) {
    if (action.init->unum < 0 || action.init->unum > 11) {
      return error("uniform number " + std::to_string(action.init->unum) + " is not in 0-11");
    }
    if (auto e = atom_error(action.init->team, "team name")) return error(*e);
    w.open("init").pair("unum", action.init->unum).pair("teamname", action.init->team).close();
  }
  if (action.beam) {
    const auto& b = *action.beam;
    if (!std::isfinite(b.x_m) || !std::isfinite(b.y_m) || !std::isfinite(b.rotation_rad)) {
      return error("beam position or rotation is not finite");
    }
    w.open("beam").number(b.x_m).number(b.y_m).number(b.rotation_rad * 180.0 / std::numbers::pi).close();
  }
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto& v = action.joint_velocity_rad_s[i];
    if (!v) continue;
    const auto id = static_cast<JointId>(i);
    const JointModel* joint = model.joint(id);
    if (!joint) return error("robot type " + std::to_string(model.type) + " has no joint " + std::string(effector_name(id)));
    if (!std::isfinite(*v)) return error("velocity for " + std::string(effector_name(id)) + " is not finite");
    const double limit = joint->max_speed_rad_s;
    const double clamped = std::clamp(*v, -limit, limit);
    report.clamped_joints += clamped != *v;
    w.open(effector_name(id)).number(clamped).close();
  }
  if (action.say) {
    if (auto e = say_error(*action.say)) return error(*e);
    w.open("say").atom(*action.say).close();
  }
  if (action.pass) w.open("pass").close();
  if (sync) w.open("syn").close();
  return report;
}

}  // namespace ssl::server_bridge
