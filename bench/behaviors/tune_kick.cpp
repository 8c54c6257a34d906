// Kick optimisation on the in-process stand-in, scored by ground truth: how far the ball ends up
// along the kick direction, less its sideways error, with a fall costing more than any distance
// earns. CMA-ES searches the ball's placement relative to the torso and, for a foot-space kick
// (foot_kick.hpp), every number of every foot frame; for a joint-keyframe kick, the middle
// frames (both legs' pitch and roll joints and each frame's duration).
//
//   tune_kick TYPE NAME [--generations N] [--seed K] [--sigma S] [--trials T] [--target D] [--aim free]
//             [--control tune] [--inward M] [--ahead M] [--through approach] [--out FILE]
//             [--probe DX [--probe-side DY] [--foot left]]
//
// --control tune searches a foot-space kick's own controller gain, lead and feedforward (the
// <kick>'s gain_per_s, lead_s and feedforward) with its frames: how closely the swing follows
// its path. --through approach plays every trial through KickTo's own approach (below).
// Keyframe kicks keep their first frame (the stance the kick starts from) and their last one
// (the stand it ends in) as they are in the file; the recovery before it is tuned, so the kick
// ends standing. It starts from $SSL_SKILLS_DIR/skills_typeN.xml when that is set.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "behaviors/motion/keyframes.hpp"
#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/kick_to.hpp"
#include "cma_es.hpp"
#include "kick_trial.hpp"
#include "skills_file_patch.hpp"
#include "solo_robot.hpp"
#include "tool_args.hpp"

namespace {

using namespace ssl;
using behaviors::JointTargets;
using behaviors::KeyframeSequence;
using behaviors::FootFrame;
using behaviors::KickParams;
using server_bridge::JointId;
using behaviors::testing::SoloRobot;

constexpr double kDeg = 180 / std::numbers::pi;

struct Slot {
  JointId joint;
  double lo, hi;  // degrees, inside the joint limits
};
// The right leg kicks; the left one stands.
constexpr Slot kSlots[] = {
    {JointId::kRHipRoll, -40, 20},  {JointId::kRHipPitch, -23, 98}, {JointId::kRKnee, -128, -1},
    {JointId::kRAnklePitch, -43, 73}, {JointId::kRAnkleRoll, -20, 40}, {JointId::kLHipRoll, -20, 40},
    {JointId::kLHipPitch, -23, 98}, {JointId::kLKnee, -128, -1},    {JointId::kLAnklePitch, -43, 73},
    {JointId::kLAnkleRoll, -40, 20},
};
constexpr int kSlotCount = static_cast<int>(std::size(kSlots));
constexpr int kPerFrame = kSlotCount + 1;
constexpr double kMinDuration = 0.04, kMaxDuration = 0.6;
// Placement ranges: ball ahead of the torso centre and to the right of it.
constexpr double kForwardLo = 0.08, kForwardHi = 0.24, kSideLo = 0.0, kSideHi = 0.12;

double unit(double v, double lo, double hi) { return std::clamp((v - lo) / (hi - lo), 0.0, 1.0); }
double from_unit(double u, double lo, double hi) { return lo + std::clamp(u, 0.0, 1.0) * (hi - lo); }

int tuned_frames(const KickParams& k) { return std::max(0, static_cast<int>(k.motion.frames.size()) - 2); }

// Foot-space frames: every field of every frame, in these ranges.
struct FootRange {
  double FootFrame::*field;
  double lo, hi;
};
const FootRange kFootRanges[] = {
    {&behaviors::FootFrame::duration_s, 0.04, 0.8}, {&behaviors::FootFrame::sway_m, -0.02, 0.11},
    {&behaviors::FootFrame::forward_m, -0.2, 0.32}, {&behaviors::FootFrame::side_m, -0.05, 0.12},
    {&behaviors::FootFrame::lift_m, 0.0, 0.12},     {&behaviors::FootFrame::pitch_rad, -0.7, 0.7},
    {&behaviors::FootFrame::lean_rad, -0.35, 0.5},  {&behaviors::FootFrame::surge_m, -0.05, 0.12},
};
constexpr int kFootFields = static_cast<int>(std::size(kFootRanges));

// --control tune: the kick's own controller gain and lead are searched with its frames.
bool g_tune_control = false;
constexpr double kGainLo = 10, kGainHi = 80, kLeadLo = 0, kLeadHi = 0.03, kFeedLo = 0, kFeedHi = 1.2;

// The last frame is the stand the kick ends in: only its duration is tuned, so the walk takes
// over from a kick that ended where the walk's stand is.
int tuned_fields(int frame, int frames) { return frame == frames - 1 ? 1 : kFootFields; }

KickParams decode_foot(const Eigen::VectorXd& x, const KickParams& base) {
  KickParams k = base;
  const int n = static_cast<int>(base.foot_frames.size());
  for (int f = 0; f < n; ++f)
    for (int i = 0; i < tuned_fields(f, n); ++i)
      k.foot_frames[static_cast<std::size_t>(f)].*kFootRanges[i].field =
          from_unit(x[f * kFootFields + i], kFootRanges[i].lo, kFootRanges[i].hi);
  k.ball_forward_m = from_unit(x[n * kFootFields], kForwardLo, kForwardHi);
  k.ball_side_m = from_unit(x[n * kFootFields + 1], kSideLo, kSideHi);
  if (g_tune_control) {
    k.control.gain_per_s = from_unit(x[n * kFootFields + 2], kGainLo, kGainHi);
    k.control.lead_s = from_unit(x[n * kFootFields + 3], kLeadLo, kLeadHi);
    k.control.feedforward = from_unit(x[n * kFootFields + 4], kFeedLo, kFeedHi);
  }
  return k;
}

Eigen::VectorXd encode_foot(const KickParams& k) {
  const int n = static_cast<int>(k.foot_frames.size());
  // Untuned slots stay put.
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n * kFootFields + (g_tune_control ? 5 : 2), 0.5);
  for (int f = 0; f < n; ++f)
    for (int i = 0; i < tuned_fields(f, n); ++i)
      x[f * kFootFields + i] = unit(k.foot_frames[static_cast<std::size_t>(f)].*kFootRanges[i].field,
                                    kFootRanges[i].lo, kFootRanges[i].hi);
  x[n * kFootFields] = unit(k.ball_forward_m, kForwardLo, kForwardHi);
  x[n * kFootFields + 1] = unit(k.ball_side_m, kSideLo, kSideHi);
  if (g_tune_control) {
    x[n * kFootFields + 2] = unit(k.control.gain_per_s, kGainLo, kGainHi);
    x[n * kFootFields + 3] = unit(k.control.lead_s, kLeadLo, kLeadHi);
    x[n * kFootFields + 4] = unit(k.control.feedforward, kFeedLo, kFeedHi);
  }
  return x;
}

KickParams decode(const Eigen::VectorXd& x, const KickParams& base) {
  if (!base.foot_frames.empty()) return decode_foot(x, base);
  KickParams k = base;
  const int n = tuned_frames(base);
  for (int f = 0; f < n; ++f) {
    auto& frame = k.motion.frames[static_cast<std::size_t>(f + 1)];
    for (int s = 0; s < kSlotCount; ++s)
      frame.pose[kSlots[s].joint] = from_unit(x[f * kPerFrame + s], kSlots[s].lo, kSlots[s].hi) / kDeg;
    frame.duration_s = from_unit(x[f * kPerFrame + kSlotCount], kMinDuration, kMaxDuration);
  }
  k.ball_forward_m = from_unit(x[n * kPerFrame], kForwardLo, kForwardHi);
  k.ball_side_m = from_unit(x[n * kPerFrame + 1], kSideLo, kSideHi);
  return k;
}

Eigen::VectorXd encode(const KickParams& k) {
  if (!k.foot_frames.empty()) return encode_foot(k);
  const int n = tuned_frames(k);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n * kPerFrame + 2, 0.5);
  JointTargets carried;
  for (int f = 0; f <= n; ++f) {
    const auto& frame = k.motion.frames[static_cast<std::size_t>(f)];
    carried.overlay(frame.pose);
    if (f == 0) continue;
    for (int s = 0; s < kSlotCount; ++s)
      if (const auto& v = carried[kSlots[s].joint])
        x[(f - 1) * kPerFrame + s] = unit(*v * kDeg, kSlots[s].lo, kSlots[s].hi);
    x[(f - 1) * kPerFrame + kSlotCount] = unit(frame.duration_s, kMinDuration, kMaxDuration);
  }
  x[n * kPerFrame] = unit(k.ball_forward_m, kForwardLo, kForwardHi);
  x[n * kPerFrame + 1] = unit(k.ball_side_m, kSideLo, kSideHi);
  return x;
}

struct Outcome {
  double score = -10;
  double distance_m = 0, side_m = 0;
  bool fell = false;
  double reach = 0;  // the distance, or its closeness to --target
  double fall_cost = 0;
};

bool g_trace = false;  // --trace on: uprightness around each attempt
double g_target_m = 0;  // --target D: score the distance's closeness to D instead of its length

// --aim free: the side error is judged against the candidate's own mean direction rather than
// straight ahead, since KickTo faces a kick's angle_deg the other way; only the scatter about
// that direction costs, and a direction more than kFreeAngleRad off.
bool g_aim_free = false;
constexpr double kFreeAngleRad = 0.26;

double aimed_score(const std::vector<Outcome>& os) {
  double angle_sum = 0;
  int angles = 0;
  for (const auto& o : os)
    if (!o.fell && o.distance_m > 0.5) {
      angle_sum += std::atan2(o.side_m, o.distance_m);
      ++angles;
    }
  const double angle = angles > 0 ? angle_sum / angles : 0.0;
  double sum = 0;
  for (const auto& o : os) {
    const double scatter = std::abs(o.side_m - o.distance_m * std::tan(angle));
    sum += o.reach - 0.5 * scatter - 0.5 * std::max(0.0, std::abs(angle) - kFreeAngleRad) * o.distance_m -
           o.fall_cost;
  }
  return sum / static_cast<double>(os.size());
}

// `offset` shifts the ball from the wanted placement (the approach is never exact); `left`
// kicks a foot-space kick with the left foot, the offset mirrored with it.
Outcome attempt(SoloRobot& robot, const behaviors::SkillParams& params, const KickParams& k,
                const Eigen::Vector2d& offset, bool left = false) {
  left = left && !k.foot_frames.empty();
  const double side = left ? -k.ball_side_m : k.ball_side_m;  // right of the torso, for the right foot
  const Eigen::Vector2d ball(-6.0, 0.0);
  const auto& model = robot.player().model();
  const agent::ForwardKinematics fk(model);
  behaviors::WalkEngine engine(fk, params);
  // The targets are made after the player has perceived the cycle, as the skills make them,
  // and tracked with the gains the agent uses: the walk's while it stands aligned at the ball,
  // the kick's own in the kick, the shared ones in the stand after it.
  behaviors::ControlHistory control;
  const behaviors::ControlGains* gains = &params.walk_control;
  auto act = [&](auto&& make_targets) {
    robot.cycle_with([&] {
      JointTargets t = make_targets();
      behaviors::KickTo::hold_head(params, t);  // as the skill holds it
      server_bridge::Action a;
      behaviors::write_commands(
          behaviors::track(t, robot.player().world().self.joints, model, *gains, control), model, a);
      return a;
    });
  };
  auto stand = [&] { return engine.stand_pose(robot.player().world().self.tilt); };
  robot.trainer(server_bridge::trainer::ball_position({-1, 8, 0.042}));  // out of the way while settling
  // Placed twice: a robot the last attempt left on the ground first gets back into the stand pose.
  for (int round = 0; round < 2; ++round) {
    robot.place(ball.x() - k.ball_forward_m, ball.y() + side, 0);
    for (int i = 0; i < 40; ++i) act(stand);
  }
  // The ball where the torso now really is, plus the offset.
  const auto t0 = robot.truth();
  const Eigen::Vector2d placed = Eigen::Vector2d(t0.torso_m.x(), t0.torso_m.y()) +
                                 Eigen::Vector2d(k.ball_forward_m, -side) +
                                 Eigen::Vector2d(offset.x(), left ? -offset.y() : offset.y());
  robot.trainer(server_bridge::trainer::ball_state({placed.x(), placed.y(), 0.042}, {0, 0, 0}));
  if (g_trace) {
    const auto t = robot.truth();
    const auto bb = robot.ball_truth();
    const Eigen::Vector3d rel = t.torso_rotation.transpose() * (*bb - t.torso_m);
    std::printf("kick start: ball rel fwd %.3f left %.3f torso z %.3f joints:", rel.y(), -rel.x(), t.torso_m.z());
    for (double a : robot.player().world().self.joints) std::printf(" %.1f", a * 57.3);
    std::printf("\n");
  }
  gains = &k.control;
  // --trace: how the ball left the foot: its speed over the ground over its first 0.1 s of
  // flight, and the top of its flight, which say whether a kick rolls the ball or lifts it.
  // (The ground truth may repeat a cycle's position, so the speed is over a span.)
  double top_z = 0, elapsed = 0, launched_at = -1, launch_speed = 0;
  Eigen::Vector3d launch_from = Eigen::Vector3d::Zero();
  auto watch_ball = [&] {
    elapsed += 0.02;
    const auto b = robot.ball_truth();
    if (!b) return;
    top_z = std::max(top_z, b->z());
    const double moved = (b->head<2>() - placed).norm();
    if (launched_at < 0 && moved > 0.01) {
      launched_at = elapsed;
      launch_from = *b;
    } else if (launched_at >= 0 && launch_speed == 0 && elapsed - launched_at > 0.099) {
      launch_speed = (*b - launch_from).head<2>().norm() / (elapsed - launched_at);
    }
  };
  if (k.foot_frames.empty()) {
    behaviors::KeyframePlayer player;
    player.start(k.motion, robot.player().world().self.joints);
    while (!player.done()) {
      act([&] { return player.step(0.02); });
      watch_ball();
    }
  } else {
    for (double t = 0.02; t < behaviors::total_s(k.foot_frames) + 0.02; t += 0.02) {
      act([&] {
        return engine.foot_pose(
            behaviors::foot_kick_pose(k.foot_frames, t, left ? behaviors::Leg::kLeft : behaviors::Leg::kRight),
            robot.player().world().self.tilt);
      });
      watch_ball();
    }
  }
  if (g_trace) std::printf("  settled uprightness %.2f; after the kick %.2f\n", t0.uprightness, robot.truth().uprightness);
  gains = &params.control;
  Outcome o;
  Eigen::Vector3d last(placed.x(), placed.y(), 0);
  double lowest = robot.truth().uprightness;
  for (int i = 0; i < 300; ++i) {
    act(stand);
    if (i < 50) watch_ball();
    if (i % 10 == 9) {
      const auto b = robot.ball_truth();
      lowest = std::min(lowest, robot.truth().uprightness);
      if (!b) break;
      const bool still = (*b - last).norm() < 0.005;
      last = *b;
      if (still && i > 60) break;
    }
  }
  if (g_trace)
    std::printf(
        "  ball: %.2f m/s over the ground in its first 0.1 s, from %.2f s into the kick; top of its flight "
        "%.3f m (its centre; 0.042 lying)\n",
        launch_speed, launched_at, top_z);
  o.fell = lowest < 0.6;
  o.distance_m = last.x() - placed.x();
  o.side_m = (last.y() - placed.y()) * (left ? -1 : 1);  // toward the support foot's side
  // A fall costs more than any distance earns, and less the longer the robot stayed up, so
  // the search has a slope toward kicks it survives.
  o.reach = g_target_m > 0 ? -std::abs(o.distance_m - g_target_m) : o.distance_m;
  o.fall_cost = o.fell ? 4.0 + 4.0 * (0.6 - std::max(lowest, -1.0)) : 0.0;
  o.score = o.reach - 0.5 * std::abs(o.side_m) - o.fall_cost;
  return o;
}

// --through approach: the kick played by the agent's own KickTo after an approach from a start
// round the ball (0.6-1.5 m away, any bearing, roughly facing it) toward a target 12 m away in
// any direction, trial t always from the same start (as bench_kick_approach draws them, from a
// seed of its own): the kick then starts from the stance, posture and placement the walk and
// the stop really leave, which a robot placed in the stand does not reproduce (a kick tuned
// that way to 8 m went 5 m through the approach), and a kick whose placement the approach
// cannot reach in 20 s scores nothing.
constexpr double kApproachTargetM = 12;
constexpr int kApproachCycles = 1000;

Outcome attempt_through_approach(int type, const behaviors::SkillParams& params, const KickParams& k,
                                 int trial) {
  behaviors::SkillParams live = params;
  for (auto& kp : live.kicks)
    if (kp.name == k.name) kp = k;
  std::mt19937 rng(1000u + static_cast<unsigned>(trial));
  const behaviors::testing::KickStart s = behaviors::testing::draw_kick_start(rng, 1.5);
  // Scored by --target's rule, but always kicked at a 12 m target, well inside the long kick's range.
  const auto t =
      behaviors::testing::kick_trial_round_the_ball(type, s.distance_m, s.bearing_rad, s.heading_offset_rad,
                                                    kApproachTargetM, s.target_rad, kApproachCycles, &live);
  Outcome o;
  o.fell = t.fell;
  o.distance_m = t.kicked ? t.distance_m * std::cos(t.direction_rad) : 0.0;
  // Toward the support foot's side, as attempt() measures it: KickTo already aimed off by the
  // kick's angle, so this is what is left of it.
  const bool left_foot = t.placed_truth && t.placed_truth->y() > 0;
  o.side_m = t.distance_m * std::sin(t.direction_rad) * (left_foot ? -1 : 1);
  o.reach = g_target_m > 0 ? -std::abs(o.distance_m - g_target_m) : o.distance_m;
  o.fall_cost = o.fell ? 4.0 : 0.0;
  o.score = o.reach - 0.5 * std::abs(o.side_m) - o.fall_cost;
  return o;
}

std::string kick_xml(const KickParams& k, const std::string& original) {
  // The original opening tag with the new placement, then the frames.
  std::string open = original.substr(original.find("<kick name=\"" + k.name + "\""));
  open = open.substr(0, open.find('>') + 1);
  bench::set_attribute(open, "kick", "ball_forward_m", k.ball_forward_m);
  bench::set_attribute(open, "kick", "ball_side_m", k.ball_side_m);
  bench::set_attribute(open, "kick", "angle_deg", k.angle_rad * kDeg);
  if (g_tune_control) {
    bench::set_attribute(open, "kick", "gain_per_s", k.control.gain_per_s);
    bench::set_attribute(open, "kick", "lead_s", k.control.lead_s);
    bench::set_attribute(open, "kick", "feedforward", k.control.feedforward);
  }
  std::string x = "  " + open + "\n";
  char buf[256];
  for (const auto& f : k.foot_frames) {
    std::snprintf(
        buf, sizeof buf,
        "    <foot duration_s=\"%.3f\" sway_m=\"%.4f\" forward_m=\"%.4f\" side_m=\"%.4f\" lift_m=\"%.4f\" "
        "pitch_deg=\"%.1f\" lean_deg=\"%.1f\" surge_m=\"%.4f\"/>\n",
        f.duration_s, f.sway_m, f.forward_m, f.side_m, f.lift_m, f.pitch_rad * kDeg, f.lean_rad * kDeg,
        f.surge_m);
    x += buf;
  }
  for (const auto& f : k.motion.frames) {
    std::snprintf(buf, sizeof buf, "    <frame duration_s=\"%.3f\">\n", f.duration_s);
    x += buf;
    for (std::size_t i = 0; i < f.pose.angle_rad.size(); ++i) {
      if (!f.pose.angle_rad[i]) continue;
      std::snprintf(buf, sizeof buf, "      <joint name=\"%s\" deg=\"%.1f\"/>\n",
                    std::string(server_bridge::perceptor_name(static_cast<JointId>(i))).c_str(),
                    *f.pose.angle_rad[i] * kDeg);
      x += buf;
    }
    x += "    </frame>\n";
  }
  x += "  </kick>";
  return x;
}

void write_kick(const KickParams& k, int type, const std::string& out) {
  std::string xml = bench::read_text(bench::skills_file(type));
  bench::set_element(xml, "<kick name=\"" + k.name + "\"", "</kick>", kick_xml(k, xml));
  bench::write_skills(out, xml);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: tune_kick TYPE NAME [--generations N] [--seed K] [--sigma S] [--trials T] [--target "
                 "D] [--aim free] [--control tune] [--inward M] [--ahead M] [--through approach] [--foot "
                 "left] [--out FILE]\n");
    return 2;
  }
  const auto parsed_type = bench::parse_type(argv[1]);
  if (!parsed_type || !bench::options_paired(argc, argv, 3)) return 2;
  const int type = *parsed_type;
  const std::string name = argv[2];
  int generations = 60, trials = 1;
  unsigned seed = 1;
  double sigma = 0.15;
  std::string out;
  std::optional<double> probe;  // --probe DX: one attempt with the ball DX further ahead, then exit
  double probe_side = 0;  // --probe-side DY: and DY toward the body's centre line
  double inward = 0;      // --inward M: every trial's ball M further toward the centre line
  double ahead = 0;       // --ahead M: and M further ahead
  bool through = false;   // --through approach: every trial through KickTo's approach
  bool left = false;  // --foot left: the probe kicks with the left foot
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string_view a = argv[i];
    if (a == "--generations") generations = std::atoi(argv[i + 1]);
    else if (a == "--seed") seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--sigma") sigma = std::atof(argv[i + 1]);
    else if (a == "--trials") trials = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--out") out = argv[i + 1];
    else if (a == "--trace") g_trace = std::string_view(argv[i + 1]) == "on";
    else if (a == "--inward")
      inward = std::atof(argv[i + 1]);
    else if (a == "--ahead")
      ahead = std::atof(argv[i + 1]);
    else if (a == "--through") {
      through = std::string_view(argv[i + 1]) == "approach";
      if (!through) {
        std::fprintf(stderr, "--through takes 'approach'\n");
        return 2;
      }
    } else if (a == "--probe")
      probe = std::atof(argv[i + 1]);
    else if (a == "--probe-side") probe_side = std::atof(argv[i + 1]);
    else if (a == "--target") g_target_m = std::atof(argv[i + 1]);
    else if (a == "--foot") left = std::string_view(argv[i + 1]) == "left";
    else if (a == "--aim")
      g_aim_free = std::string_view(argv[i + 1]) == "free";
    else if (a == "--control")
      g_tune_control = std::string_view(argv[i + 1]) == "tune";
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const auto& params = SoloRobot::params_for(type);
  const KickParams* base = nullptr;
  for (const auto& k : params.kicks)
    if (k.name == name) base = &k;
  if (!base || (base->foot_frames.empty() && tuned_frames(*base) < 1)) {
    std::fprintf(stderr, "no kick '%s' with foot frames or at least 3 keyframes in type %d's skills\n", name.c_str(),
                 type);
    return 2;
  }
  // The robot placed in the stand for every attempt; through the approach each trial has its own.
  std::optional<SoloRobot> placed;
  if (!through || probe) {
    placed.emplace(type, [](const agent::WorldState&) { return agent::Decision::stand(); });
    placed->trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  }
  auto robot = [&]() -> SoloRobot& { return *placed; };
  if (probe) {
    const Outcome o = attempt(robot(), params, *base, {*probe, probe_side}, left);
    std::printf("probe %.3f: ball %.2f m ahead, %.2f m to the side%s\n", *probe, o.distance_m, o.side_m,
                o.fell ? ", fell" : "");
    return 0;
  }
  // Placement errors the approach leaves (kick_tolerance_m): each trial uses the next one, and
  // foot-space kicks alternate the feet (KickTo kicks with either).
  // --inward M shifts them all M toward the body's centre line: KickTo stops as soon as the ball
  // is inside its tolerance, so the ball lies short of a placement far out to the side
  // (bench_kick_approach prints where it really lay); --ahead M shifts them M further ahead.
  const double tol = params.approach.kick_tolerance_m;
  std::vector<Eigen::Vector2d> offsets = {{0, 0}, {tol * 0.6, 0}, {0, tol * 0.6}, {-tol * 0.6, -tol * 0.6}};
  for (auto& o : offsets) o += Eigen::Vector2d(ahead, inward);
  auto evaluate = [&](const KickParams& k, Outcome* first = nullptr) {
    double sum = 0;
    std::vector<Outcome> os;
    for (int t = 0; t < trials; ++t) {
      const Outcome o = through ? attempt_through_approach(type, params, k, t)
                                : attempt(robot(), params, k,
                                          offsets[static_cast<std::size_t>(t) % offsets.size()], t % 2 == 1);
      if (first && t == 0) *first = o;
      sum += o.score;
      os.push_back(o);
    }
    return g_aim_free ? aimed_score(os) : sum / trials;
  };
  {
    Outcome o;
    const double s = evaluate(*base, &o);
    std::printf("start: score %.3f, ball %.2f m ahead, %.2f m to the side%s\n", s, o.distance_m, o.side_m,
                o.fell ? ", fell" : "");
  }
  bench::CmaEs cma(encode(*base), sigma, seed);
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x = cma.mean();
  for (int g = 0; g < generations; ++g) {
    const auto xs = cma.ask();
    std::vector<double> scores;
    for (const auto& x : xs) {
      scores.push_back(evaluate(decode(x, *base)));
      if (scores.back() > best) {
        best = scores.back();
        best_x = x;
        if (!out.empty()) write_kick(decode(x, *base), type, out);  // a stopped run keeps its best
      }
    }
    cma.tell(xs, scores);
    std::printf("gen %3d: best of gen %.3f, best %.3f, sigma %.3f\n", g, *std::max_element(scores.begin(), scores.end()),
                best, cma.sigma());
    std::fflush(stdout);
  }
  KickParams k = decode(best_x, *base);
  std::printf("best: score %.3f; repeats with placement errors:\n", best);
  // The mean direction of the repeats becomes the kick's angle_deg, which KickTo aims off by.
  double angle_sum = 0;
  int angles = 0;
  const std::size_t repeats = through ? 8 : offsets.size();
  for (std::size_t i = 0; i < repeats; ++i) {
    const Outcome o = through ? attempt_through_approach(type, params, k, static_cast<int>(i))
                              : attempt(robot(), params, k, offsets[i], i % 2 == 1);
    if (through)
      std::printf("  approach %zu: ball %.2f m ahead, %.2f m to the side%s\n", i, o.distance_m, o.side_m,
                  o.fell ? ", fell" : (o.distance_m > 0 ? "" : ", not kicked"));
    else
      std::printf("  offset (%.3f, %.3f): ball %.2f m ahead, %.2f m to the side%s\n", offsets[i].x(),
                  offsets[i].y(), o.distance_m, o.side_m, o.fell ? ", fell" : "");
    if (!o.fell && o.distance_m > 0.5) {
      angle_sum += std::atan2(o.side_m, o.distance_m);
      ++angles;
    }
  }
  // Through the approach the direction left over is on top of the angle KickTo already aimed off by.
  if (angles > 0) k.angle_rad = (through ? k.angle_rad : 0.0) + angle_sum / angles;
  std::printf("angle toward the support foot's side: %.1f deg\n", k.angle_rad * kDeg);
  std::printf("%s\n", kick_xml(k, bench::read_text(bench::skills_file(type))).c_str());
  if (!out.empty()) {
    write_kick(k, type, out);
    std::printf("written to %s\n", out.c_str());
  }
  return 0;
}
