#pragma once
// Pushes a standing robot over onto its front, back or a side with its own ankles (no trainer
// help): ankle pitch (roll) drives the shanks over flat feet, the hips bend with them.
// Pushes of other speeds leave the robot lying otherwise (legs bent or straight, still rolling
// or not), as falls in a game do; a get-up is judged from each.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "behaviors/skills/get_up.hpp"
#include "solo_robot.hpp"

namespace ssl::behaviors::testing {

struct Push {
  double ankle_rad_s = 4.0;
  double hip_per_ankle = 0.75;  // hip pitch speed against the ankle's, opposite sign
};
inline constexpr Push kPushes[] = {{4.0, 0.75}, {2.0, 0.0}, {6.0, 0.75}, {3.0, 1.5}, {5.0, 0.3}};
// Twelve more, never used in tuning: whether a get-up holds on falls it was not tuned on.
inline constexpr Push kOtherPushes[] = {{1.5, 0.0}, {1.5, 1.0}, {2.5, 0.5}, {2.5, 1.8},
                                        {3.5, 0.0}, {3.5, 1.2}, {4.5, 0.5}, {4.5, 1.8},
                                        {5.5, 0.0}, {5.5, 1.2}, {7.0, 0.3}, {7.0, 1.5}};

enum class Lying : std::uint8_t { kFront, kBack, kLeft, kRight };

// Drives the robot over until it lies on the wanted side by its own fall state and tilt, then
// returns whether the ground truth agrees. Once the fall state says lying the joints hold.
// Onto the front or back the ankle pitches drive the shanks over flat feet and the hip pitches
// bend with them; onto a side the ankle and hip rolls do the same.
// The loop stops on what the agent perceives, not on the ground truth: the monitor's update may
// be a step ahead of the percept or not (the server steps while the agent thinks), and a loop
// stopped by it would not run alike from one run to the next.
inline bool tip_over(SoloRobot& robot, Lying side, Push push = {}, int max_cycles = 150) {
  const bool sideways = side == Lying::kLeft || side == Lying::kRight;
  const auto lying = side == Lying::kFront  ? agent::FallState::kFallenFront
                     : side == Lying::kBack ? agent::FallState::kFallenBack
                     : side == Lying::kLeft ? agent::FallState::kFallenLeft
                                            : agent::FallState::kFallenRight;
  const bool positive = side == Lying::kFront || side == Lying::kLeft;
  const JointId ankles[] = {sideways ? JointId::kLAnkleRoll : JointId::kLAnklePitch,
                            sideways ? JointId::kRAnkleRoll : JointId::kRAnklePitch};
  const JointId hips[] = {sideways ? JointId::kLHipRoll : JointId::kLHipPitch,
                          sideways ? JointId::kRHipRoll : JointId::kRHipPitch};
  // On a side the shoulder props the torso up to about 70 degrees.
  const double lying_up_z = sideways ? 0.45 : 0.2, lying_uprightness = sideways ? 0.45 : 0.4;
  for (int i = 0; i < max_cycles; ++i) {
    server_bridge::Action a;
    write_commands(JointCommands{}, robot.player().model(), a);
    const bool down = robot.player().world().self.fall == lying;
    const double v = down ? 0.0 : positive ? push.ankle_rad_s : -push.ankle_rad_s;
    for (const JointId j : ankles) a.joint_velocity_rad_s[server_bridge::index_of(j)] = v;
    for (const JointId j : hips) a.joint_velocity_rad_s[server_bridge::index_of(j)] = -push.hip_per_ankle * v;
    robot.cycle(a);
    const auto& self = robot.player().world().self;
    if (std::getenv("SSL_DEBUG_FALL") && i % 10 == 0)
      std::printf("tip %d: fall %d upright %.2f pitch %.2f roll %.2f\n", i, static_cast<int>(self.fall),
                  robot.truth().uprightness, self.tilt.pitch_rad(), self.tilt.roll_rad());
    if (self.fall == lying && self.tilt.up.z() < lying_up_z) {
      // The agent's tilt runs ahead of the fall in a fast one (the accelerometer feels the
      // fall as well as gravity): a tenth of a second more and the robot is down.
      for (int k = 0; k < 5; ++k) robot.cycle(a);
      return robot.truth().uprightness < lying_uprightness;
    }
  }
  return false;
}

inline bool tip_over(SoloRobot& robot, bool front, Push push = {}, int max_cycles = 150) {
  return tip_over(robot, front ? Lying::kFront : Lying::kBack, push, max_cycles);
}

struct GetUpTrial {
  bool lay_down = false;   // the push left it lying on the wanted side
  bool up = false;         // upright by its own world model, the get-up over, for a second
  double seconds = -1;     // from lying to the get-up's end, when up
  double uprightness = 0;  // ground truth at the end
  int attempts = 0;
  // Of the last get-up, from lying: the get-up begins while the push still holds the joints,
  // and what it spent lying before the clock started is left out.
  GetUp::Phases phases;
};

// A robot of `type` standing in PlayOn is pushed over and left to its skills: how long from
// lying until the get-up is over and the robot stands (and stays so for a second).
inline GetUpTrial get_up_trial(int type, Lying lying, Push push, double max_s = 10) {
  SoloRobot robot(type, [](const agent::WorldState&) { return agent::Decision::stand(); });
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(-2, 0, 0);
  robot.run(25);
  GetUpTrial r;
  r.lay_down = tip_over(robot, lying, push);
  if (!r.lay_down) return r;
  const int max_cycles = static_cast<int>(max_s / 0.02);
  int cycles = 0, upright_for = 0;
  double lying_before_s = 0;
  if (const auto* g = dynamic_cast<const GetUp*>(robot.player().registry().find(agent::BehaviourId::kGetUp));
      g && robot.player().registry().current() == agent::BehaviourId::kGetUp)
    lying_before_s = g->phases().lying_s;
  while (cycles < max_cycles + 50 && upright_for < 50) {
    robot.cycle();
    ++cycles;
    const auto& reg = robot.player().registry();
    if (const auto* g = dynamic_cast<const GetUp*>(reg.find(agent::BehaviourId::kGetUp))) {
      r.attempts = std::max(r.attempts, g->attempts());
      r.phases = g->phases();
      if (r.phases.lying_s >= lying_before_s) r.phases.lying_s -= lying_before_s;
    }
    const bool up = robot.player().world().self.fall == agent::FallState::kUpright &&
                    reg.current() != agent::BehaviourId::kGetUp;
    upright_for = up ? upright_for + 1 : 0;
    if (std::getenv("SSL_DEBUG_FALL") && cycles % 5 == 0) {
      const auto t = robot.truth();
      const Eigen::Vector3d right = t.torso_rotation * Eigen::Vector3d::UnitX();
      std::printf("  %.2f s: upright %.2f right.z %.2f torso z %.2f fall %d attempts %d %s\n", 0.02 * cycles,
                  t.uprightness, right.z(), t.torso_m.z(), static_cast<int>(robot.player().world().self.fall),
                  r.attempts, std::string(reg.find(reg.current())->name()).c_str());
    }
  }
  r.up = upright_for == 50 && cycles - upright_for <= max_cycles;
  if (r.up) r.seconds = 0.02 * (cycles - upright_for);
  r.uprightness = robot.truth().uprightness;
  return r;
}

inline GetUpTrial get_up_trial(int type, bool front, Push push, double max_s = 10) {
  return get_up_trial(type, front ? Lying::kFront : Lying::kBack, push, max_s);
}

}  // namespace ssl::behaviors::testing
