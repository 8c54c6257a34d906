#pragma once
// The NAO's hinge joints (protocol.md 6.1), in one fixed order so that joint state is an array
// indexed by id everywhere (percepts, commands, kinematics). Which joints a robot type has, and
// their limits and speeds, come from its robot model file.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ssl::server_bridge {

enum class JointId : std::uint8_t {
  kNeckYaw, kNeckPitch,
  kRShoulderPitch, kRShoulderYaw, kRArmRoll, kRElbow,
  kLShoulderPitch, kLShoulderYaw, kLArmRoll, kLElbow,
  kRHipYawPitch, kRHipRoll, kRHipPitch, kRKnee, kRAnklePitch, kRAnkleRoll,
  kLHipYawPitch, kLHipRoll, kLHipPitch, kLKnee, kLAnklePitch, kLAnkleRoll,
  kRToe, kLToe,
};
inline constexpr std::size_t kJointCount = 24;

// Perceptor (HJ) and effector names as the server spells them.
inline constexpr std::array<std::string_view, kJointCount> kJointPerceptorNames{
    "hj1",  "hj2",  "raj1", "raj2", "raj3", "raj4", "laj1", "laj2", "laj3", "laj4", "rlj1", "rlj2",
    "rlj3", "rlj4", "rlj5", "rlj6", "llj1", "llj2", "llj3", "llj4", "llj5", "llj6", "rlj7", "llj7"};
inline constexpr std::array<std::string_view, kJointCount> kJointEffectorNames{
    "he1",  "he2",  "rae1", "rae2", "rae3", "rae4", "lae1", "lae2", "lae3", "lae4", "rle1", "rle2",
    "rle3", "rle4", "rle5", "rle6", "lle1", "lle2", "lle3", "lle4", "lle5", "lle6", "rle7", "lle7"};

constexpr std::size_t index_of(JointId id) { return static_cast<std::size_t>(id); }

std::optional<JointId> joint_from_perceptor(std::string_view name);
std::optional<JointId> joint_from_effector(std::string_view name);
inline std::string_view perceptor_name(JointId id) { return kJointPerceptorNames[index_of(id)]; }
inline std::string_view effector_name(JointId id) { return kJointEffectorNames[index_of(id)]; }

}  // namespace ssl::server_bridge
