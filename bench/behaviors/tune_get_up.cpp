// Get-up keyframe optimisation on the in-process stand-in: CMA-ES over the poses and durations
// of the get-up frames (left and right symmetric unless --asymmetric), scored by ground truth: how
// upright and how high the torso is over the second of two seconds of standing after the motion,
// minus the motion's duration (0.15 a second, --duration-weight), with partial credit for the best torso pose
// on the way, for crouching on both feet when the stand frame begins, and for bringing the centre of mass
// over the feet while both are down. With --goal roll the motion is a roll onto the front instead. Starts
// from the shipped keyframes and prints the best as a <motion> element, ready to paste.
//
//   tune_get_up TYPE front|back [--generations N] [--seed K] [--sigma S] [--frames F] [--trials T]
//               [--out FILE] [--trace on] [--asymmetric on] [--goal roll] [--lie-first on|off]
//               [--duration-weight W] [--still-rad-s R] [--still-cycles N] [--stand-duration on]
//               [--count-settle on]
//
// Each candidate is scored by the mean over T attempts (each starts from however the robot
// came to rest, which varies). A motion marked lie_first (or any, with --lie-first on) starts
// each attempt lying straight and still, as the skill plays it. It starts from
// $SSL_SKILLS_DIR/skills_typeN.xml when set.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "behaviors/motion/keyframes.hpp"
#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/get_up.hpp"
#include "cma_es.hpp"
#include "fall_helpers.hpp"
#include "skills_file_patch.hpp"
#include "solo_robot.hpp"
#include "tool_args.hpp"

namespace {

using namespace ssl;
using behaviors::JointTargets;
using behaviors::KeyframeSequence;
using behaviors::testing::SoloRobot;
using server_bridge::JointId;

constexpr double kDeg = 180 / std::numbers::pi;

// The right side's joints a frame sets (the left is mirrored), with the ranges searched, in
// degrees (inside the joint limits), and the frame's duration.
struct Slot {
  JointId joint;
  const char* name;
  double lo, hi;
};
constexpr Slot kSlots[] = {
    {JointId::kRShoulderPitch, "raj1", -118, 118},
    {JointId::kRShoulderYaw, "raj2", -93, -1},
    {JointId::kRArmRoll, "raj3", -118, 118},  // turns the elbow's bend into the sagittal plane
    {JointId::kRElbow, "raj4", 1, 88},
    {JointId::kRHipYawPitch, "rlj1", -88, -1},
    {JointId::kRHipRoll, "rlj2", -43, 23},
    {JointId::kRHipPitch, "rlj3", -23, 98},
    {JointId::kRKnee, "rlj4", -128, -1},
    {JointId::kRAnklePitch, "rlj5", -43, 73},
    {JointId::kRAnkleRoll, "rlj6", -23, 43},
};
constexpr int kSlotCount = static_cast<int>(std::size(kSlots));
constexpr double kMinDuration = 0.06, kMaxDuration = 0.8;
// --count-settle on: the duration cost also covers the stand held after the motion until the
// torso is still, as the skill holds it (GetUp), so that a motion ending in a sway pays for it.
bool g_count_settle = false;
// --stand-duration on: the duration of the last frame (the rise into the stand, otherwise kept
// as shipped) is searched too, in this range.
constexpr double kMinStand = 0.2, kMaxStand = 0.8;
bool g_tune_stand = false;

// --asymmetric: each frame sets both sides (a roll onto the front needs them to differ); the
// left side's values are searched in the right side's (mirrored) coordinates.
bool g_asymmetric = false;
// --goal roll: the motion is to end lying on the front (the front get-up then follows), so it
// keeps its own last pose and is judged by how prone the robot lies after it.
bool g_roll = false;
// Whether the tuned motion starts lying straight and still (KeyframeSequence::lie_first): the
// shipped motion's setting unless --lie-first says otherwise.
bool g_lie_first = false;
// When its lying torso counts as still (KeyframeSequence::still_rad_s, still_cycles): the
// shipped motion's unless --still-rad-s / --still-cycles say otherwise.
double g_still_rad_s = behaviors::StillnessWatch::kRate_rad_s;
int g_still_cycles = behaviors::StillnessWatch::kCycles;
// --duration-weight: the score's cost per second of motion (a faster get-up is worth this much).
double g_duration_weight = 0.15;

int per_frame() { return kSlotCount * (g_asymmetric ? 2 : 1) + 1; }

JointTargets side_from(const Eigen::VectorXd& x, int at) {
  JointTargets right;
  for (int s = 0; s < kSlotCount; ++s) {
    const double u = std::clamp(x[at + s], 0.0, 1.0);
    right[kSlots[s].joint] = (kSlots[s].lo + u * (kSlots[s].hi - kSlots[s].lo)) / kDeg;
  }
  return right;
}

void side_to(const JointTargets& right, Eigen::VectorXd& x, int at) {
  for (int s = 0; s < kSlotCount; ++s)
    if (const auto& v = right[kSlots[s].joint])
      x[at + s] = std::clamp((*v * kDeg - kSlots[s].lo) / (kSlots[s].hi - kSlots[s].lo), 0.0, 1.0);
}

// The tuned frames followed by the last frame of the shipped motion (the stand it ends in).
KeyframeSequence decode(const Eigen::VectorXd& x, int frames, const behaviors::Keyframe& last) {
  KeyframeSequence seq;
  seq.name = "tuned";
  seq.lie_first = g_lie_first;
  seq.still_rad_s = g_still_rad_s;
  seq.still_cycles = g_still_cycles;
  const int n = per_frame();
  for (int f = 0; f < frames; ++f) {
    behaviors::Keyframe k;
    const JointTargets right = side_from(x, f * n);
    k.pose = right;
    k.pose.overlay(behaviors::mirrored(g_asymmetric ? side_from(x, f * n + kSlotCount) : right));
    k.duration_s = kMinDuration + std::clamp(x[f * n + n - 1], 0.0, 1.0) * (kMaxDuration - kMinDuration);
    seq.frames.push_back(k);
  }
  if (!g_roll) {
    seq.frames.push_back(last);
    if (g_tune_stand)
      seq.frames.back().duration_s =
          kMinStand + std::clamp(x[frames * n], 0.0, 1.0) * (kMaxStand - kMinStand);
  }
  return seq;
}

Eigen::VectorXd encode(const KeyframeSequence& seq, int frames) {
  const int n = per_frame();
  Eigen::VectorXd x = Eigen::VectorXd::Constant(frames * n + (g_tune_stand ? 1 : 0), 0.5);
  if (g_tune_stand && !seq.frames.empty())
    x[frames * n] =
        std::clamp((seq.frames.back().duration_s - kMinStand) / (kMaxStand - kMinStand), 0.0, 1.0);
  JointTargets carried;
  const int tuned = static_cast<int>(seq.frames.size()) - (g_roll ? 0 : 1);
  // Frames beyond the start motion's own begin as copies of its last one (the added frame
  // starts as a pause in the final pose).
  for (int f = 0; f < frames && !seq.frames.empty(); ++f) {
    const auto& k = seq.frames[f < tuned ? static_cast<std::size_t>(f) : seq.frames.size() - 1];
    carried.overlay(k.pose);
    side_to(carried, x, f * n);
    if (g_asymmetric) side_to(behaviors::mirrored(carried), x, f * n + kSlotCount);
    x[f * n + n - 1] = std::clamp((k.duration_s - kMinDuration) / (kMaxDuration - kMinDuration), 0.0, 1.0);
  }
  return x;
}

struct Outcome {
  double score = -10;
  double up_after_s = -1;  // motion start to upright, -1 if never
  double uprightness = 0, torso_z = 0;
};

bool g_trace = false;  // --trace: the torso through the first attempt, every 0.1 s

// How far the centre of mass is ahead of the middle of the soles (m), horizontally along the
// way the feet point; from the robot's own joint angles and the true torso orientation. A
// crouch can only rise once this is near zero: a sit-up that ends with it far behind falls
// back, however high the torso got on the way.
double com_ahead_of_feet(const agent::ForwardKinematics& fk, const agent::JointAngles& joints,
                         const server_bridge::RobotTruth& truth) {
  const auto& model = fk.model();
  const agent::BodyPoses poses = fk.compute(joints);
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double mass = 0;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    com += model.bodies[b].mass_kg * poses[static_cast<int>(b)].translation();
    mass += model.bodies[b].mass_kg;
  }
  com /= mass;
  const Eigen::Vector3d feet = 0.5 * (agent::sole_centre(model, poses, fk.left_foot_body()) +
                                      agent::sole_centre(model, poses, fk.right_foot_body()));
  const Eigen::Vector3d d = truth.torso_rotation * (com - feet);
  // Both feet's forward axes: a spread of the legs turns them apart, their sum stays forward.
  Eigen::Vector3d toward =
      truth.torso_rotation * ((poses[fk.left_foot_body()].linear() + poses[fk.right_foot_body()].linear()) *
                              Eigen::Vector3d::UnitY());
  toward.z() = 0;
  if (toward.norm() < 1e-6) return -1;  // a foot pointing straight up: nowhere near a crouch
  toward.normalize();
  return d.x() * toward.x() + d.y() * toward.y();
}

Outcome attempt(SoloRobot& robot, const behaviors::SkillParams& params, const KeyframeSequence& seq,
                bool front, double stand_z) {
  Outcome o;
  // Each attempt is pushed over in the next of the pushes (each leaves the robot lying
  // otherwise), and its joints are then held (the player's own get-up would start otherwise) for
  // a time that differs from one attempt to the next: in play the get-up starts as soon as the
  // fall is seen, while the robot may still be moving, so a motion has to work from a fall that
  // has not settled too. Four rest times against five pushes: twenty attempts before a repeat.
  static int attempts = 0;
  const int attempt_no = attempts++;
  const auto& push = behaviors::testing::kPushes[attempt_no % std::size(behaviors::testing::kPushes)];
  constexpr int kRestCycles[] = {0, 40, 8, 20};
  // Placed twice, so the previous attempt's posture does not carry into this one's fall; a
  // failed tip-over is the set-up's fault, not the candidate's, so it is tried again.
  bool lying = false;
  for (int tries = 0; tries < 3 && !lying; ++tries) {
    robot.place(-4, 0, 0);
    robot.run(30);
    robot.place(-4, 0, 0);
    robot.run(30);
    lying = behaviors::testing::tip_over(robot, front, push, 200);
  }
  if (!lying) return o;
  const auto& model = robot.player().model();
  {
    server_bridge::Action still;
    behaviors::write_commands(behaviors::JointCommands{}, model, still);
    for (int i = 0; i < kRestCycles[attempt_no % std::size(kRestCycles)]; ++i) robot.cycle(still);
  }
  const agent::ForwardKinematics fk(model);
  behaviors::WalkEngine engine(fk, params);
  // The targets are made after the player has perceived the cycle, as the skills make them, and
  // tracked as the player tracks them (the last commands for a lead, the last targets for a
  // feedforward).
  behaviors::ControlHistory control;
  auto act = [&](auto&& make_targets) {
    robot.cycle_with([&] {
      const JointTargets t = make_targets();
      server_bridge::Action a;
      behaviors::write_commands(
          behaviors::track(t, robot.player().world().self.joints, model, params.control, control), model, a);
      return a;
    });
  };
  // A lie_first motion starts lying straight and still in the skill (GetUp: a throw from the
  // back needs the same start every time); so does every attempt here.
  if (seq.lie_first) {
    behaviors::LyingPhase phase;
    phase.reset(seq);
    do {
      act([] { return behaviors::lying_pose(); });
    } while (!phase.done(robot.player().world().self.tilt, robot.player().world().self.joints, 0.02));
  }
  behaviors::KeyframePlayer player;
  player.start(seq, robot.player().world().self.joints);
  int cycle = 0;
  // The best torso pose reached during the motion: partial credit for getting part of the way,
  // so that the search can climb towards a squat before any candidate stands.
  double best_pose = 0;
  // Crouched on both feet, torso raised, when the stand frame begins: the state a stand can
  // start from, rewarded before any candidate manages the stand itself.
  double squat = 0;
  bool squat_seen = false;
  // The closest the centre of mass came to over the feet while both were down: the dense
  // signal a search from the back needs, where the torso's height alone leads to a sit-up.
  double balance = 0;
  auto trace = [&](std::size_t frame) {
    if (!g_trace || cycle % 5 != 0) return;
    const auto truth = robot.truth();
    const auto& self = robot.player().world().self;
    auto deg = [&](JointId j) { return self.joints[server_bridge::index_of(j)] * kDeg; };
    const Eigen::Vector3d forward = truth.torso_rotation * Eigen::Vector3d::UnitY();
    std::printf(
        "  %.2f s frame %zu: uprightness %.2f, forward z %.2f, right z %.2f, torso z %.3f | arm %.0f hip "
        "%.0f knee %.0f "
        "ankle %.0f yaw-pitch %.0f roll %.0f | feet %d%d | com ahead %.3f\n",
        0.02 * cycle, frame, truth.uprightness, forward.z(),
        (truth.torso_rotation * Eigen::Vector3d::UnitX()).z(), truth.torso_m.z(),
        deg(JointId::kRShoulderPitch), deg(JointId::kRHipPitch), deg(JointId::kRKnee),
        deg(JointId::kRAnklePitch), deg(JointId::kRHipYawPitch), deg(JointId::kRHipRoll),
        self.foot_contact[0] ? 1 : 0, self.foot_contact[1] ? 1 : 0,
        com_ahead_of_feet(fk, self.joints, truth));
  };
  while (!player.done()) {
    act([&] {
      JointTargets t = player.step(0.02);
      t[JointId::kNeckYaw] = 0.0;
      t[JointId::kNeckPitch] = 0.0;
      return t;
    });
    ++cycle;
    trace(player.frame_index());
    if (!squat_seen && player.frame_index() + 1 >= seq.frames.size()) {
      // Entering the stand frame: is the robot crouched on both feet, torso up?
      squat_seen = true;
      const auto truth = robot.truth();
      const auto& feet = robot.player().world().self.foot_contact;
      if (feet[0] && feet[1])
        squat =
            0.5 + std::clamp(truth.uprightness, 0.0, 1.0) + std::clamp(truth.torso_m.z() / stand_z, 0.0, 1.0);
    }
    if (cycle % 5 == 0) {
      const auto truth = robot.truth();
      best_pose = std::max(best_pose, std::clamp(truth.uprightness, -1.0, 1.0) +
                                          2 * std::clamp(truth.torso_m.z() / stand_z, 0.0, 1.1));
      const auto& self = robot.player().world().self;
      if (self.foot_contact[0] && self.foot_contact[1]) {
        const double ahead = com_ahead_of_feet(fk, self.joints, truth);
        balance = std::max(balance, 1 - std::clamp(std::abs(ahead) / 0.15, 0.0, 1.0));
      }
    }
  }
  double sum = 0;
  int n = 0;
  // Two seconds of standing, judged over the second: a motion that comes up with momentum it
  // cannot stop falls over within it.
  const int hold = 100;
  const JointTargets final_pose = player.step(0);
  behaviors::SettlePhase settle;
  double settle_s = -1;
  for (int i = 0; i < hold; ++i) {
    act([&] { return g_roll ? final_pose : engine.stand_pose(robot.player().world().self.tilt); });
    ++cycle;
    if (settle_s < 0 && settle.done(robot.player().world().self.tilt, 0.02)) settle_s = settle.elapsed_s();
    trace(seq.frames.size());
    if (g_roll && i % 5 == 4 && i >= hold / 2) {
      const Eigen::Vector3d forward = robot.truth().torso_rotation * Eigen::Vector3d::UnitY();
      sum += std::clamp(-forward.z(), -1.0, 1.0);
      ++n;
      o.uprightness = forward.z();
    } else if (i % 5 == 4) {
      const auto truth = robot.truth();
      const double up = std::clamp(truth.uprightness, -1.0, 1.0);
      const double height = std::clamp(truth.torso_m.z() / stand_z, 0.0, 1.1);
      if (o.up_after_s < 0 && up > 0.9 && height > 0.85) o.up_after_s = 0.02 * cycle;
      if (i >= hold / 2) {
        sum += up + 2 * height;
        ++n;
      }
      o.uprightness = up;
      o.torso_z = truth.torso_m.z();
    }
  }
  g_trace = false;
  if (g_roll) {
    const bool prone =
        robot.player().world().self.fall == agent::FallState::kFallenFront && o.uprightness < -0.8;
    o.score = sum / n - g_duration_weight * seq.total_s() + (prone ? 1.0 : 0.0);
    o.up_after_s = prone ? seq.total_s() : -1;
    return o;
  }
  const bool up = o.uprightness > 0.9 && o.torso_z > 0.85 * stand_z;
  const double duration_s = seq.total_s() + (g_count_settle ? std::max(settle_s, 0.0) : 0.0);
  o.score =
      sum / n + 0.3 * best_pose + 0.5 * squat + balance - g_duration_weight * duration_s + (up ? 1.0 : 0.0);
  if (!up) o.up_after_s = -1;
  return o;
}

std::string motion_xml(const KeyframeSequence& seq, bool front) {
  std::string x;
  char buf[160];
  std::string still;
  if (seq.still_rad_s != behaviors::StillnessWatch::kRate_rad_s ||
      seq.still_cycles != behaviors::StillnessWatch::kCycles) {
    std::snprintf(buf, sizeof buf, " still_rad_s=\"%g\" still_cycles=\"%d\"", seq.still_rad_s,
                  seq.still_cycles);
    still = buf;
  }
  std::snprintf(buf, sizeof buf, "  <motion name=\"%s\"%s%s>\n", front ? "get_up_front" : "get_up_back",
                seq.lie_first ? " lie_first=\"true\"" : "", still.c_str());
  x += buf;
  for (const auto& k : seq.frames) {
    std::snprintf(buf, sizeof buf, "    <frame duration_s=\"%.3f\">\n", k.duration_s);
    x += buf;
    JointTargets carried = k.pose;
    for (std::size_t i = 0; i < carried.angle_rad.size(); ++i) {
      const auto& v = carried.angle_rad[i];
      if (!v) continue;
      const auto id = static_cast<JointId>(i);
      if (id == JointId::kNeckYaw || id == JointId::kNeckPitch) continue;
      std::snprintf(buf, sizeof buf, "      <joint name=\"%s\" deg=\"%.1f\"/>\n",
                    std::string(server_bridge::perceptor_name(id)).c_str(), *v * kDeg);
      x += buf;
    }
    x += "    </frame>\n";
  }
  x += "  </motion>";
  return x;
}

void write_motion(const KeyframeSequence& seq, int type, bool front, const std::string& out) {
  std::string xml = bench::read_text(bench::skills_file(type));
  bench::set_motion(xml, front ? "get_up_front" : "get_up_back", motion_xml(seq, front));
  bench::write_skills(out, xml);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: tune_get_up TYPE front|back [--generations N] [--seed K] [--sigma S] [--frames F] "
                 "[--trials T] [--out FILE] [--trace on] [--asymmetric on] [--goal roll] [--lie-first "
                 "on|off] [--duration-weight W]\n");
    return 2;
  }
  const auto parsed_type = bench::parse_type(argv[1]);
  if (!parsed_type) return 2;
  const std::string_view side = argv[2];
  if (side != "front" && side != "back") {
    std::fprintf(stderr, "the side must be front or back, not '%s'\n", argv[2]);
    return 2;
  }
  if (!bench::options_paired(argc, argv, 3)) return 2;
  const int type = *parsed_type;
  const bool front = side == "front";
  int generations = 60, frames = 4, trials = 1;
  std::string out;
  unsigned seed = 1;
  double sigma = 0.2;
  std::optional<bool> lie_first;
  std::optional<double> still_rad_s;
  std::optional<int> still_cycles;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string_view a = argv[i];
    if (a == "--generations")
      generations = std::atoi(argv[i + 1]);
    else if (a == "--seed")
      seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--sigma")
      sigma = std::atof(argv[i + 1]);
    else if (a == "--frames")
      frames = std::atoi(argv[i + 1]);
    else if (a == "--trials")
      trials = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--out")
      out = argv[i + 1];
    else if (a == "--trace")
      g_trace = std::string_view(argv[i + 1]) == "on";
    else if (a == "--asymmetric")
      g_asymmetric = std::string_view(argv[i + 1]) == "on";
    else if (a == "--goal")
      g_roll = std::string_view(argv[i + 1]) == "roll";
    else if (a == "--lie-first")
      lie_first = std::string_view(argv[i + 1]) == "on";
    else if (a == "--count-settle")
      g_count_settle = std::string_view(argv[i + 1]) == "on";
    else if (a == "--stand-duration")
      g_tune_stand = std::string_view(argv[i + 1]) == "on";
    else if (a == "--still-rad-s")
      still_rad_s = std::atof(argv[i + 1]);
    else if (a == "--still-cycles")
      still_cycles = std::atoi(argv[i + 1]);
    else if (a == "--duration-weight")
      g_duration_weight = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (frames < 1 || frames > 8) {
    std::fprintf(stderr, "--frames must be 1-8\n");
    return 2;
  }
  const auto& params = SoloRobot::params_for(type);
  KeyframeSequence shipped = front ? params.get_up_front : params.get_up_back;
  if (lie_first) shipped.lie_first = *lie_first;
  g_lie_first = shipped.lie_first;
  if (still_rad_s) shipped.still_rad_s = *still_rad_s;
  if (still_cycles) shipped.still_cycles = *still_cycles;
  if (shipped.still_rad_s <= 0 || shipped.still_cycles < 1) {
    std::fprintf(stderr, "--still-rad-s must be > 0 and --still-cycles >= 1\n");
    return 2;
  }
  g_still_rad_s = shipped.still_rad_s;
  g_still_cycles = shipped.still_cycles;
  SoloRobot robot(type, [](const agent::WorldState&) { return agent::Decision::stand(); });
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(-4, 0, 0);
  robot.run(50);
  const double stand_z = robot.truth().torso_m.z();

  const auto last = shipped.frames.back();
  {
    const Outcome o = attempt(robot, params, shipped, front, stand_z);
    std::printf("start: score %.3f, %s, uprightness %.2f, torso z %.3f (standing %.3f)\n", o.score,
                o.up_after_s < 0 ? "not up" : ("up after " + std::to_string(o.up_after_s) + " s").c_str(),
                o.uprightness, o.torso_z, stand_z);
  }
  bench::CmaEs cma(encode(shipped, frames), sigma, seed);
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x = cma.mean();
  for (int g = 0; g < generations; ++g) {
    const auto xs = cma.ask();
    std::vector<double> scores;
    for (const auto& x : xs) {
      double sum = 0;
      for (int k = 0; k < trials; ++k)
        sum += attempt(robot, params, decode(x, frames, last), front, stand_z).score;
      scores.push_back(sum / trials);
      if (scores.back() > best) {
        best = scores.back();
        best_x = x;
        if (!out.empty())
          write_motion(decode(x, frames, last), type, front, out);  // a stopped run keeps its best
      }
    }
    cma.tell(xs, scores);
    std::printf("gen %3d: best of gen %.3f, best %.3f, sigma %.3f\n", g,
                *std::max_element(scores.begin(), scores.end()), best, cma.sigma());
    std::fflush(stdout);
  }
  const KeyframeSequence seq = decode(best_x, frames, last);
  int ups = 0;
  double worst = 0;
  for (int i = 0; i < 5; ++i) {
    const Outcome o = attempt(robot, params, seq, front, stand_z);
    if (o.up_after_s >= 0) ++ups;
    worst = std::max(worst, o.up_after_s);
  }
  std::printf("best: score %.3f; up in %d of 5 repeats, slowest %.2f s\n", best, ups, worst);
  const std::string motion = motion_xml(seq, front);
  std::printf("%s\n", motion.c_str());
  if (!out.empty()) {
    write_motion(seq, type, front, out);
    std::printf("written to %s\n", out.c_str());
  }
  return 0;
}
