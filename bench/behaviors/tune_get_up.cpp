// Get-up keyframe optimisation on the in-process stand-in: CMA-ES over the poses and durations
// of the get-up frames (left and right symmetric), scored by ground truth: how upright and how
// high the torso is after the motion and a second of standing, minus the motion's duration.
// Starts from the shipped keyframes and prints the best as a <motion> element, ready to paste.
//
//   tune_get_up TYPE front|back [--generations N] [--seed K] [--sigma S] [--frames F] [--trials T]
//               [--out FILE]
//
// Each candidate is scored by the mean over T attempts (each starts from however the robot
// came to rest, which varies). It starts from $SSL_SKILLS_DIR/skills_typeN.xml when set.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "behaviors/motion/keyframes.hpp"
#include "behaviors/motion/walk_engine.hpp"
#include "cma_es.hpp"
#include "fall_helpers.hpp"
#include "skills_file_patch.hpp"
#include "solo_robot.hpp"

namespace {

using namespace ssl;
using behaviors::JointTargets;
using behaviors::KeyframeSequence;
using server_bridge::JointId;
using behaviors::testing::SoloRobot;

constexpr double kDeg = 180 / std::numbers::pi;

// The right side's joints a frame sets (the left is mirrored), with the ranges searched, in
// degrees (inside the joint limits), and the frame's duration.
struct Slot {
  JointId joint;
  const char* name;
  double lo, hi;
};
constexpr Slot kSlots[] = {
    {JointId::kRShoulderPitch, "raj1", -118, 118}, {JointId::kRShoulderYaw, "raj2", -93, -1},
    {JointId::kRElbow, "raj4", 1, 88},             {JointId::kRHipYawPitch, "rlj1", -88, -1},
    {JointId::kRHipRoll, "rlj2", -43, 23},         {JointId::kRHipPitch, "rlj3", -23, 98},
    {JointId::kRKnee, "rlj4", -128, -1},           {JointId::kRAnklePitch, "rlj5", -43, 73},
    {JointId::kRAnkleRoll, "rlj6", -23, 43},
};
constexpr int kSlotCount = static_cast<int>(std::size(kSlots));
constexpr int kPerFrame = kSlotCount + 1;
constexpr double kMinDuration = 0.06, kMaxDuration = 0.8;

JointTargets symmetric(const JointTargets& right) {
  JointTargets t = right;
  t.overlay(behaviors::mirrored(right));
  return t;
}

// The tuned frames followed by the last frame of the shipped motion (the stand it ends in).
KeyframeSequence decode(const Eigen::VectorXd& x, int frames, const behaviors::Keyframe& last) {
  KeyframeSequence seq;
  seq.name = "tuned";
  for (int f = 0; f < frames; ++f) {
    behaviors::Keyframe k;
    JointTargets right;
    for (int s = 0; s < kSlotCount; ++s) {
      const double u = std::clamp(x[f * kPerFrame + s], 0.0, 1.0);
      right[kSlots[s].joint] = (kSlots[s].lo + u * (kSlots[s].hi - kSlots[s].lo)) / kDeg;
    }
    k.pose = symmetric(right);
    k.duration_s = kMinDuration + std::clamp(x[f * kPerFrame + kSlotCount], 0.0, 1.0) * (kMaxDuration - kMinDuration);
    seq.frames.push_back(k);
  }
  seq.frames.push_back(last);
  return seq;
}

Eigen::VectorXd encode(const KeyframeSequence& seq, int frames) {
  Eigen::VectorXd x = Eigen::VectorXd::Constant(frames * kPerFrame, 0.5);
  JointTargets carried;
  for (int f = 0; f < frames && f < static_cast<int>(seq.frames.size()) - 1; ++f) {
    const auto& k = seq.frames[static_cast<std::size_t>(f)];
    carried.overlay(k.pose);
    for (int s = 0; s < kSlotCount; ++s)
      if (const auto& v = carried[kSlots[s].joint])
        x[f * kPerFrame + s] = std::clamp((*v * kDeg - kSlots[s].lo) / (kSlots[s].hi - kSlots[s].lo), 0.0, 1.0);
    x[f * kPerFrame + kSlotCount] = std::clamp((k.duration_s - kMinDuration) / (kMaxDuration - kMinDuration), 0.0, 1.0);
  }
  return x;
}

struct Outcome {
  double score = -10;
  double up_after_s = -1;  // motion start to upright, -1 if never
  double uprightness = 0, torso_z = 0;
};

bool g_trace = false;  // --trace: the torso through the first attempt, every 0.1 s

Outcome attempt(SoloRobot& robot, const behaviors::SkillParams& params, const KeyframeSequence& seq, bool front,
                double stand_z) {
  // Placed twice, so the previous attempt's posture does not carry into this one's fall.
  robot.place(-4, 0, 0);
  robot.run(30);
  robot.place(-4, 0, 0);
  robot.run(30);
  Outcome o;
  if (!behaviors::testing::tip_over(robot, front, 200)) return o;
  const auto& model = robot.player().model();
  {
    // At rest on the ground, joints held (the player's own get-up would start otherwise).
    server_bridge::Action still;
    behaviors::write_commands(behaviors::JointCommands{}, model, still);
    for (int i = 0; i < 40; ++i) robot.cycle(still);
  }
  behaviors::KeyframePlayer player;
  player.start(seq, robot.player().world().self.joints);
  const agent::ForwardKinematics fk(model);
  behaviors::WalkEngine engine(fk, params);
  auto act = [&](const JointTargets& t) {
    server_bridge::Action a;
    behaviors::write_commands(behaviors::p_control(t, robot.player().world().self.joints, model, params.control), model,
                              a);
    robot.cycle(a);
  };
  int cycle = 0;
  while (!player.done()) {
    JointTargets t = player.step(0.02);
    t[JointId::kNeckYaw] = 0.0;
    t[JointId::kNeckPitch] = 0.0;
    act(t);
    ++cycle;
    if (g_trace && cycle % 5 == 0) {
      const auto truth = robot.truth();
      std::printf("  %.2f s frame %zu: uprightness %.2f, torso z %.3f\n", 0.02 * cycle, player.frame_index(),
                  truth.uprightness, truth.torso_m.z());
    }
  }
  g_trace = false;
  double sum = 0;
  int n = 0;
  const int hold = 50;
  for (int i = 0; i < hold; ++i) {
    act(engine.stand_pose(robot.player().world().self.tilt));
    ++cycle;
    if (i % 5 == 4) {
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
  const bool up = o.uprightness > 0.9 && o.torso_z > 0.85 * stand_z;
  o.score = sum / n - 0.15 * seq.total_s() + (up ? 1.0 : 0.0);
  if (!up) o.up_after_s = -1;
  return o;
}

std::string motion_xml(const KeyframeSequence& seq, bool front) {
  std::string x;
  char buf[160];
  std::snprintf(buf, sizeof buf, "  <motion name=\"%s\">\n", front ? "get_up_front" : "get_up_back");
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
    std::fprintf(stderr, "usage: tune_get_up TYPE front|back [--generations N] [--seed K] [--sigma S] [--frames F] [--trials T] [--out FILE] [--trace on]\n");
    return 2;
  }
  const int type = std::atoi(argv[1]);
  const bool front = std::string_view(argv[2]) == "front";
  int generations = 60, frames = 4, trials = 1;
  std::string out;
  unsigned seed = 1;
  double sigma = 0.2;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string_view a = argv[i];
    if (a == "--generations") generations = std::atoi(argv[i + 1]);
    else if (a == "--seed") seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--sigma") sigma = std::atof(argv[i + 1]);
    else if (a == "--frames") frames = std::atoi(argv[i + 1]);
    else if (a == "--trials") trials = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--out") out = argv[i + 1];
    else if (a == "--trace") g_trace = std::string_view(argv[i + 1]) == "on";
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (type < 0 || type > 4 || frames < 1 || frames > 8) {
    std::fprintf(stderr, "TYPE must be 0-4, --frames 1-8\n");
    return 2;
  }
  const auto& params = SoloRobot::params_for(type);
  const KeyframeSequence& shipped = front ? params.get_up_front : params.get_up_back;
  SoloRobot robot(type, [](const agent::WorldState&) { return agent::Decision::stand(); });
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  robot.place(-4, 0, 0);
  robot.run(50);
  const double stand_z = robot.truth().torso_m.z();

  const auto last = shipped.frames.back();
  {
    const Outcome o = attempt(robot, params, shipped, front, stand_z);
    std::printf("start: score %.3f, %s, uprightness %.2f, torso z %.3f (standing %.3f)\n", o.score,
                o.up_after_s < 0 ? "not up" : ("up after " + std::to_string(o.up_after_s) + " s").c_str(), o.uprightness,
                o.torso_z, stand_z);
  }
  bench::CmaEs cma(encode(shipped, frames), sigma, seed);
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x = cma.mean();
  for (int g = 0; g < generations; ++g) {
    const auto xs = cma.ask();
    std::vector<double> scores;
    for (const auto& x : xs) {
      double sum = 0;
      for (int k = 0; k < trials; ++k) sum += attempt(robot, params, decode(x, frames, last), front, stand_z).score;
      scores.push_back(sum / trials);
      if (scores.back() > best) {
        best = scores.back();
        best_x = x;
        if (!out.empty()) write_motion(decode(x, frames, last), type, front, out);  // a stopped run keeps its best
      }
    }
    cma.tell(xs, scores);
    std::printf("gen %3d: best of gen %.3f, best %.3f, sigma %.3f\n", g, *std::max_element(scores.begin(), scores.end()),
                best, cma.sigma());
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
