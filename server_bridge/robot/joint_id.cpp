#include "server_bridge/robot/joint_id.hpp"

namespace ssl::server_bridge {
namespace {

// Names are 3-4 characters; a linear scan over 24 is as fast as any map and needs no set-up.
std::optional<JointId> find(const std::array<std::string_view, kJointCount>& names, std::string_view name) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (names[i] == name) return static_cast<JointId>(i);
  }
  return std::nullopt;
}

}  // namespace

std::optional<JointId> joint_from_perceptor(std::string_view name) { return find(kJointPerceptorNames, name); }
std::optional<JointId> joint_from_effector(std::string_view name) { return find(kJointEffectorNames, name); }

}  // namespace ssl::server_bridge
