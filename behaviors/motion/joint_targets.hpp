#pragma once
// What a skill asks of the joints each cycle: target angles, turned into joint velocities by a
// per-joint P controller (v = k * (target - current), clamped), the way the scripts that
// recorded the real-server traces drive the hinge motors (protocol.md 6.2: the effector sets a
// velocity, the motor holds it for the step).
#include <array>
#include <optional>

#include "agent/kinematics/forward_kinematics.hpp"
#include "server_bridge/effector/action.hpp"
#include "server_bridge/robot/joint_id.hpp"

namespace ssl::behaviors {

using server_bridge::JointId;
using server_bridge::kJointCount;

// Target angle per joint (radians); an empty slot leaves the joint free (velocity 0).
struct JointTargets {
  std::array<std::optional<double>, kJointCount> angle_rad{};

  std::optional<double>& operator[](JointId id) { return angle_rad[server_bridge::index_of(id)]; }
  const std::optional<double>& operator[](JointId id) const { return angle_rad[server_bridge::index_of(id)]; }
  // Slots set in `other` overwrite ours (a sub-behaviour owning some joints).
  void overlay(const JointTargets& other);
};

// Target joint velocities (rad/s), what an Action carries.
struct JointCommands {
  std::array<std::optional<double>, kJointCount> velocity_rad_s{};
};

struct ControlGains {
  double gain_per_s = 20;        // k of v = k * error
  double max_speed_rad_s = 6.0;  // below every type's motor limit (protocol.md 6.4)
  // The server applies a command a cycle after the percept it answers (fixtures README: a
  // command sent after percept k shows first in percept k+2), so the joint still moves by the
  // last command before this one acts. With lead_s > 0 the error is taken from the angle
  // predicted that far ahead by the last command, which lets a higher gain track without
  // overshooting; 0 is the plain P controller.
  double lead_s = 0;
  // A P controller lags a moving target by its rate over the gain, so a fast swing falls short
  // of its path. With feedforward > 0 that fraction of the target's own rate (from this cycle's
  // and the last cycle's targets) is added to the command; a target that jumped faster than
  // the joint can follow (a new behaviour's first pose) gets none. 0 is the plain controller.
  double feedforward = 0;
};

inline constexpr double kControlCycleS = 0.02;  // one server cycle: the targets' time step

// Targets are clamped 1 degree inside the model's joint range first, so the controller never
// drives a joint onto its stop (where the server ignores commands). Joints the type lacks are skipped.
// `previous` is the last cycle's commands (used when gains.lead_s > 0), `previous_targets` the
// last cycle's targets (used when gains.feedforward > 0).
JointCommands p_control(const JointTargets& targets, const agent::JointAngles& current,
                        const server_bridge::RobotModel& model, const ControlGains& gains,
                        const JointCommands* previous = nullptr,
                        const JointTargets* previous_targets = nullptr);

// What a controller carries from one cycle to the next: the commands it sent (for the lead) and
// the targets they aimed at (for the feedforward).
struct ControlHistory {
  JointCommands sent;
  JointTargets targets;
};

// p_control from the history, which then holds this cycle's commands and targets.
JointCommands track(const JointTargets& targets, const agent::JointAngles& current,
                    const server_bridge::RobotModel& model, const ControlGains& gains,
                    ControlHistory& history);

// Copies the commands into an Action's joint slots (velocity 0 for untargeted joints the type has).
void write_commands(const JointCommands& commands, const server_bridge::RobotModel& model,
                    server_bridge::Action& action);

// The same motion on the other side of the body: left and right swapped, and the joints whose
// axis is not the x axis negated (a reflection x -> -x flips rotations about y and z).
JointTargets mirrored(const JointTargets& t);

}  // namespace ssl::behaviors
