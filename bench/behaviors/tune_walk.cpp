// Walk parameter optimisation on the in-process stand-in: CMA-ES over the fast gait (the
// <fast_walk> element) of one hetero type, scored by ground-truth distance walked straight ahead
// from standstill, with falls, drift and turning penalised. Prints the best parameters as the
// attributes of skills_typeN.xml and, with --out, writes the patched file.
//
//   tune_walk TYPE [--generations N] [--seconds S] [--seed K] [--sigma S] [--out FILE] [--report on]
//            [--control fixed] [--check N] [--game-runs N] [--game-seed S] [--straight-runs N]
//            [--curve-runs N] [--keep ATTRIBUTE]...
//
// --report on walks the start parameters at a range of commands from a stand, then turns on
// the spot after walks of several speeds and lengths, and prints what each realized.
//
// --check N walks the start parameters N times 10 s straight ahead from the spawn posture, N
// times a 10 s curve and N times 10 s of changing commands (seeds from 1000, which the tuning's
// --game-seed 1-900 and --game-runs up to 99 never reach), each with the head at another point
// of its scan, prints the falls and exits 1 if there were any: the tuning sees one start of
// each, so a tuned gait is checked so before it is shipped.
//
// It starts from $SSL_SKILLS_DIR/skills_typeN.xml when that is set (see solo_robot.hpp), else
// from the shipped file.
//
// --keep ATTRIBUTE holds that <fast_walk> or <walk_control> number at the start file's value
// (e.g. toe_off_deg, to search a gait around a roll the search would otherwise drop).
//
// Each candidate walks straight ahead twice (--straight-runs N: N times), at half and a quarter
// of its top speed, a curve twice as long as the straight runs (--curve-runs N: N times, the head
// at another point of its scan each time), half speed with a side step, a
// stop from full speed, and 10 s of commands changing every second as in a game (--game-runs N:
// N such runs), so that a gait that only survives one exact start or one speed does not win.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "behaviors/motion/walk_engine.hpp"
#include "behaviors/skills/head_scan.hpp"
#include "cma_es.hpp"
#include "skills_file_patch.hpp"
#include "solo_robot.hpp"
#include "tool_args.hpp"

namespace {

using namespace ssl;
using behaviors::SkillParams;
using behaviors::testing::SoloRobot;

constexpr double kDeg = 180 / std::numbers::pi;

struct Knob {
  const char* element;
  const char* attribute;
  double lo, hi;      // in the file's unit
  double file_scale;  // file value = field * file_scale
  double& (*field)(SkillParams&);
};

#define SSL_KNOB(e, a, lo, hi, scale, expr) Knob{e, a, lo, hi, scale, [](SkillParams& p) -> double& { return expr; }}
const std::vector<Knob>& all_knobs() {
  static const std::vector<Knob> k = {
      SSL_KNOB("fast_walk", "step_period_s", 0.06, 0.30, 1, p.fast_walk.step_period_s),
      SSL_KNOB("fast_walk", "double_support", 0.0, 0.4, 1, p.fast_walk.double_support),
      SSL_KNOB("fast_walk", "lift_m", 0.005, 0.07, 1, p.fast_walk.lift_m),
      SSL_KNOB("fast_walk", "sway_m", 0.0, 0.05, 1, p.fast_walk.sway_m),
      SSL_KNOB("fast_walk", "max_forward_m", 0.04, 0.25, 1, p.fast_walk.max_forward_m),
      // The start's ramp reaches the reader's bounds: the ranges once stopped at 0.06 m and 0.5 a
      // step, and the tuned gaits sat against them while a quicker start walked faster.
      SSL_KNOB("fast_walk", "step_change_m", 0.005, 0.2, 1, p.fast_walk.step_change_m),
      SSL_KNOB("fast_walk", "balance_gain", -1.0, 1.0, 1, p.fast_walk.balance_gain),
      SSL_KNOB("fast_walk", "foot_height_m", 0.26, 0.38, 1, p.fast_walk.foot_height_m),
      SSL_KNOB("fast_walk", "foot_forward_m", -0.06, 0.04, 1, p.fast_walk.foot_forward_m),
      SSL_KNOB("fast_walk", "foot_spread_m", -0.01, 0.04, 1, p.fast_walk.foot_spread_m),
      SSL_KNOB("fast_walk", "torso_lean_deg", -6, 30, kDeg, p.fast_walk.torso_lean_rad),
      SSL_KNOB("fast_walk", "blend_per_step", 0.05, 1.0, 1, p.fast_walk.blend_per_step),
      SSL_KNOB("fast_walk", "speed_up_blend_per_step", 0.05, 1.0, 1, p.fast_walk.speed_up_blend_per_step),
      SSL_KNOB("fast_walk", "speed_up_step_change_m", 0.005, 0.2, 1, p.fast_walk.speed_up_step_change_m),
      SSL_KNOB("fast_walk", "swing_flat", 0.0, 0.9, 1, p.fast_walk.swing_flat),
      SSL_KNOB("fast_walk", "arm_swing_rad_per_m", -8, 8, 1, p.fast_walk.arm_swing_rad_per_m),
      SSL_KNOB("fast_walk", "toe_off_deg", 0, 25, kDeg, p.fast_walk.toe_off_rad),
      SSL_KNOB("fast_walk", "toe_off_share", 0.1, 0.8, 1, p.fast_walk.toe_off_share),
      SSL_KNOB("walk_control", "gain_per_s", 10, 60, 1, p.walk_control.gain_per_s),
      SSL_KNOB("walk_control", "lead_s", 0, 0.03, 1, p.walk_control.lead_s),
      // Up to the motors' own cap (protocol.md 6.4; main() raises it to the type's fastest
      // joint): the fast gaits drive their leg joints at the controller's cap most of a step.
      SSL_KNOB("walk_control", "max_speed_rad_s", 5.0, 6.139, 1, p.walk_control.max_speed_rad_s),
      SSL_KNOB("walk_control", "feedforward", 0, 1.2, 1, p.walk_control.feedforward),
  };
  return k;
}
#undef SSL_KNOB

// What this run tunes: all of the above, or the gait alone (--control fixed keeps the file's
// controller, for a type whose stand the tuned controller cannot hold).
std::vector<Knob> g_knobs;
const std::vector<Knob>& knobs() { return g_knobs; }
// How many runs of changing commands each candidate walks, and the seed of the first (the
// others follow it); --check uses seeds from 1000.
int g_game_runs = 1;
unsigned g_game_seed = 1;
// How many straight runs at full speed each candidate walks (--straight-runs N, at least 2): the
// first from the spawn posture, the others from a stand, each with the head at another point of
// its scan. One start of each is easy to overfit; --check walks six.
int g_straight_runs = 2;
// How many times the curve at full speed is walked, each with the head at another point of its scan.
int g_curve_runs = 1;

SkillParams decode(const SkillParams& base, const Eigen::VectorXd& x) {
  SkillParams p = base;
  for (std::size_t i = 0; i < knobs().size(); ++i) {
    const auto& k = knobs()[i];
    k.field(p) = (k.lo + std::clamp(x[static_cast<Eigen::Index>(i)], 0.0, 1.0) * (k.hi - k.lo)) / k.file_scale;
  }
  return p;
}

Eigen::VectorXd encode(const SkillParams& base) {
  SkillParams p = base;
  Eigen::VectorXd x(static_cast<Eigen::Index>(knobs().size()));
  for (std::size_t i = 0; i < knobs().size(); ++i) {
    const auto& k = knobs()[i];
    x[static_cast<Eigen::Index>(i)] = std::clamp((k.field(p) * k.file_scale - k.lo) / (k.hi - k.lo), 0.0, 1.0);
  }
  return x;
}

struct Trial {
  double forward_m = 0, left_m = 0, turn_rad = 0;
  bool fell = false;
  double seconds = 0;  // how long it walked: to the fall, or 0 when it fell in the stand before
};

// One walk from a settled stand at the field's left half, facing +x. `steer` holds the start
// line the way walk_to does (turning against heading and lateral error, here from ground truth),
// so a gait that drifts pays in speed rather than in a penalty weight.
struct WalkOptions {
  bool steer = false;
  double stop_s = 0;  // > 0: that long with a zero command at the end (a stop from speed)
  // From the joints all at zero, as every robot of a game starts after it connects: bending
  // from straight legs into the stand is what some controllers cannot do.
  bool from_spawn = false;
  double head_phase_s = 0;  // where in its scan the head starts
  // Non-zero: every second a new command of the kinds walk_to gives in a game (a fast curve, a
  // turn on the spot, a slow oblique approach, backing off while turning, a stop), drawn from
  // this seed: the changes between them are what the fixed-command runs never see.
  unsigned changes_seed = 0;
  // Walked for `before_s` (then a stop until the engine is at rest) before the measured walk
  // starts: the feet as a walk leaves them, not as the stand has them.
  behaviors::WalkCommand before{};
  double before_s = 0;
};

behaviors::WalkCommand game_like_command(std::mt19937& rng, const behaviors::WalkEngine& engine) {
  const auto max = engine.max_speed();
  const double walking_turn = engine.walking_turn_rad_s();
  std::uniform_real_distribution<double> u(-1, 1);
  switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
    case 0:
      return {max.forward_m_s, 0, u(rng) * walking_turn};
    case 1:
      return {0, 0, u(rng) > 0 ? max.turn_rad_s : -max.turn_rad_s};
    case 2:
      return {(0.4 + 0.2 * u(rng)) * max.forward_m_s, u(rng) * max.left_m_s, u(rng) * walking_turn};
    case 3:
      return {-0.15 + 0.1 * u(rng), 0, u(rng) * max.turn_rad_s};
    default:
      return {};
  }
}

Trial walk(SoloRobot& robot, const SkillParams& p, const behaviors::WalkCommand& cmd, double seconds,
           const WalkOptions& o = {}) {
  const agent::ForwardKinematics fk(robot.player().model());
  behaviors::WalkEngine engine(fk, p);
  robot.place(-8, 0, 0);
  // The targets are made after the player has perceived the cycle, as the skills make them.
  behaviors::ControlHistory control;
  auto act = [&](auto&& make_targets) { robot.cycle_tracked(make_targets, p.walk_control, control); };
  // The head scans all the time, as the player's head scan has it do while standing and walking:
  // its swing is a push the gait has to stand.
  behaviors::HeadScan scan;
  auto with_head = [&](behaviors::JointTargets t) {
    scan.step({robot.player().world(), p, 0.02}, t);
    return t;
  };
  for (double s = 0; s < o.head_phase_s; s += 0.02) {
    behaviors::JointTargets skipped;
    scan.step({robot.player().world(), p, 0.02}, skipped);
  }
  // Standing is the engine at rest, as the stand skill has it.
  auto stand = [&] { return with_head(engine.step({}, 0.02, robot.player().world().self.tilt)); };
  // Placed twice: a robot that lay on the ground after the last run is first brought into the
  // stand pose (or the spawn posture), so every run starts from a stand, as a walk in a game
  // does. Two seconds of it: a controller that makes the stand itself shake falls in them.
  if (o.from_spawn) {
    behaviors::JointTargets zero;
    for (auto& a : zero.angle_rad) a = 0.0;
    // Long enough for the joints to get there from however the last run left the robot lying.
    for (int i = 0; i < 50; ++i) act([&] { return zero; });
    robot.place(-8, 0, 0);
    for (int i = 0; i < 10; ++i) act([&] { return zero; });
  } else {
    for (int i = 0; i < 25; ++i) act(stand);
    robot.place(-8, 0, 0);
  }
  Trial r;
  for (int i = 0; i < 100; ++i) {
    act(stand);
    if (i % 10 == 9 && robot.truth().uprightness < 0.6) {
      r.fell = true;
      return r;
    }
  }
  for (int i = 0; i < static_cast<int>(o.before_s / 0.02); ++i)
    act([&] { return with_head(engine.step(o.before, 0.02, robot.player().world().self.tilt)); });
  for (int i = 0; i < 150 && (i < 5 || !engine.at_rest()); ++i)
    act([&] { return with_head(engine.step({}, 0.02, robot.player().world().self.tilt)); });
  if (robot.truth().uprightness < 0.6) {
    r.fell = true;
    return r;
  }
  const auto start = robot.truth();
  double heading = start.heading_rad, turned = 0;
  const int moving = static_cast<int>(seconds / 0.02);
  const int cycles = moving + static_cast<int>(o.stop_s / 0.02);
  server_bridge::RobotTruth last = start;
  behaviors::WalkCommand command = cmd;
  const double max_turn = engine.walking_turn_rad_s();
  std::mt19937 rng(o.changes_seed);
  for (int i = 0; i < cycles; ++i) {
    if (o.changes_seed && i % 50 == 0 && i < moving) command = game_like_command(rng, engine);
    if (i == moving) command = behaviors::WalkCommand{};
    act([&] { return with_head(engine.step(command, 0.02, robot.player().world().self.tilt)); });
    if (i % 10 == 9 || i == cycles - 1) {
      last = robot.truth();
      turned += agent::wrap_angle(last.heading_rad - heading);
      heading = last.heading_rad;
      if (last.uprightness < 0.6) {
        r.fell = true;
        r.seconds = 0.02 * (i + 1);
        break;
      }
      if (o.steer && i < moving) {
        const double lateral = last.torso_m.y() - start.torso_m.y();  // start faces +x
        const double heading_error = agent::wrap_angle(last.heading_rad - start.heading_rad);
        command.turn_rad_s = std::clamp(-2.0 * heading_error - 1.0 * lateral, -max_turn, max_turn);
      }
    }
  }
  if (!r.fell) r.seconds = seconds + o.stop_s;
  const Eigen::Vector2d d(last.torso_m.x() - start.torso_m.x(), last.torso_m.y() - start.torso_m.y());
  const double c = std::cos(start.heading_rad), s = std::sin(start.heading_rad);
  r.forward_m = c * d.x() + s * d.y();
  r.left_m = -s * d.x() + c * d.y();
  r.turn_rad = turned;
  return r;
}

// Higher is better: metres per second straight ahead over two runs (their start differs with
// whatever the previous run left), less what the gait gets wrong at the speeds between the slow
// and the fast gait, in a curve, stepping sideways, when stopping from full speed and under
// commands that change as in a game; a fall costs more than any speed earns.
double score(SoloRobot& robot, const SkillParams& p, double seconds, Trial* straight_out = nullptr) {
  const behaviors::WalkEngine probe(agent::ForwardKinematics(robot.player().model()), p);
  const auto max = probe.max_speed();
  const double walking_turn = probe.walking_turn_rad_s();
  // Each run starts with the head at another point of its scan.
  auto head = [&](int run) { return p.head.scan_period_s * run / 7; };
  // Extra runs take the phases between those (halves of the sevenths).
  auto between = [&](int extra) { return p.head.scan_period_s * (2 * extra + 1) / 14; };
  double f = 0;
  for (int run = 0; run < g_straight_runs; ++run) {
    const double phase = run < 2 ? head(run) : between(run - 2);
    const Trial a = walk(robot, p, {max.forward_m_s, 0, 0}, seconds,
                         {.steer = true, .from_spawn = run == 0, .head_phase_s = phase});
    if (straight_out && run == 0) *straight_out = a;
    f += (a.forward_m - std::abs(a.left_m)) / seconds / g_straight_runs;
    if (a.fell) return f - 1.0 - (seconds - a.seconds) / seconds;
  }
  for (const double share : {0.5, 0.25}) {
    const double want = share * max.forward_m_s;
    const Trial m =
        walk(robot, p, {want, 0, 0}, 4, {.steer = true, .head_phase_s = head(share > 0.3 ? 2 : 3)});
    if (m.fell) return f - 0.8;
    f -= 0.5 * std::abs(m.forward_m / m.seconds - want);
  }
  for (int run = 0; run < g_curve_runs; ++run) {
    const double phase = run == 0 ? head(4) : between(run - 1);
    const Trial b =
        walk(robot, p, {max.forward_m_s, 0, 0.5 * walking_turn}, 2 * seconds, {.head_phase_s = phase});
    // Surviving more of them ranks higher, and still under a fall in the side step after them.
    if (b.fell) return f - 0.7 + 0.04 * run / g_curve_runs;
  }
  // Forward and sideways at once, as the approach to a kick asks.
  const Trial d = walk(robot, p, {0.5 * max.forward_m_s, -max.left_m_s, 0}, 4, {.head_phase_s = head(5)});
  if (d.fell) return f - 0.65;
  const Trial s =
      walk(robot, p, {max.forward_m_s, 0, 0}, 3, {.steer = true, .stop_s = 2.0, .head_phase_s = head(6)});
  if (s.fell) return f - 0.6;
  for (int k = 0; k < g_game_runs; ++k) {
    const Trial g =
        walk(robot, p, {}, 10,
             {.head_phase_s = head(1 + 2 * k), .changes_seed = g_game_seed + static_cast<unsigned>(k)});
    if (g.fell) return f - 0.55 + 0.05 * k;  // surviving more of them ranks higher
  }
  return f;
}

void write_params(const SkillParams& p, int type, const std::string& out) {
  std::string xml = bench::read_text(bench::skills_file(type));
  SkillParams copy = p;
  for (const auto& k : knobs()) bench::set_attribute(xml, k.element, k.attribute, k.field(copy) * k.file_scale);
  bench::write_skills(out, xml);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: tune_walk TYPE [--generations N] [--seconds S] [--seed K] [--sigma S] [--out FILE] "
                 "[--control fixed] [--check N] [--game-runs N] [--game-seed S] [--straight-runs N] "
                 "[--curve-runs N] [--keep ATTRIBUTE]...\n");
    return 2;
  }
  const auto parsed_type = bench::parse_type(argv[1]);
  if (!parsed_type || !bench::options_paired(argc, argv, 2)) return 2;
  const int type = *parsed_type;
  int generations = 40;
  double seconds = 6;
  unsigned seed = 1;
  double sigma = 0.15;
  std::string out;
  bool report = false;
  bool tune_control = true;
  std::vector<std::string> kept;  // --keep ATTRIBUTE (repeatable): held at the start file's value
  int check = 0;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string_view a = argv[i];
    if (a == "--generations") generations = std::atoi(argv[i + 1]);
    else if (a == "--seconds") seconds = std::atof(argv[i + 1]);
    else if (a == "--seed") seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--sigma") sigma = std::atof(argv[i + 1]);
    else if (a == "--out") out = argv[i + 1];
    else if (a == "--report") report = std::string_view(argv[i + 1]) == "on";
    else if (a == "--check")
      check = std::atoi(argv[i + 1]);
    else if (a == "--game-runs")
      g_game_runs = std::clamp(std::atoi(argv[i + 1]), 0, 99);
    else if (a == "--straight-runs")
      g_straight_runs = std::clamp(std::atoi(argv[i + 1]), 2, 14);
    else if (a == "--curve-runs")
      g_curve_runs = std::clamp(std::atoi(argv[i + 1]), 1, 14);
    else if (a == "--game-seed")
      g_game_seed = static_cast<unsigned>(std::clamp(std::atoi(argv[i + 1]), 1, 900));
    else if (a == "--control")
      tune_control = std::string_view(argv[i + 1]) != "fixed";
    else if (a == "--keep")
      kept.emplace_back(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  SoloRobot robot(type, [](const agent::WorldState&) { return agent::Decision::stand(); });
  // The cap searched reaches the type's fastest joint: type 2's ankle pitch turns at 8.8 rad/s,
  // and a controller capped at the others' 6.1 would hold it back (each joint stays under its own).
  double fastest_joint = 0;
  for (const auto& j : robot.player().model().joints)
    fastest_joint = std::max(fastest_joint, j.max_speed_rad_s);
  for (const auto& name : kept)
    if (std::none_of(all_knobs().begin(), all_knobs().end(),
                     [&](const Knob& k) { return k.attribute == name; })) {
      std::fprintf(stderr, "--keep %s: no such number is tuned\n", name.c_str());
      return 2;
    }
  for (auto k : all_knobs()) {
    if (!tune_control && std::string_view(k.element) == "walk_control") continue;
    if (std::find(kept.begin(), kept.end(), k.attribute) != kept.end()) continue;
    if (std::string_view(k.attribute) == "max_speed_rad_s")
      k.hi = std::max(k.hi, std::floor(fastest_joint * 1000) / 1000);
    g_knobs.push_back(k);
  }
  const SkillParams base = SoloRobot::params_for(type);
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));

  if (report) {
    // How the start parameters walk at a range of commands (the tuning scores only the fastest).
    const behaviors::WalkEngine engine(agent::ForwardKinematics(robot.player().model()), base);
    const auto max = engine.max_speed();
    const double walking_turn = engine.walking_turn_rad_s();
    const std::vector<std::pair<const char*, behaviors::WalkCommand>> cases = {
        {"forward max", {max.forward_m_s, 0, 0}},
        {"forward 50%", {0.5 * max.forward_m_s, 0, 0}},
        {"forward 20%", {0.2 * max.forward_m_s, 0, 0}},
        {"forward 0.1 m/s", {0.1, 0, 0}},
        {"backward max", {-1, 0, 0}},
        {"left max", {0, max.left_m_s, 0}},
        {"right max", {0, -max.left_m_s, 0}},
        {"turn left max", {0, 0, max.turn_rad_s}},
        {"turn right max", {0, 0, -max.turn_rad_s}},
        {"curve", {max.forward_m_s, 0, 0.5 * walking_turn}},
    };
    for (const auto& [name, cmd] : cases) {
      const Trial t = walk(robot, base, cmd, 5, {.from_spawn = true});
      std::printf("%-16s cmd (%.2f, %.2f, %.0f deg/s): got (%.3f, %.3f) m/s, %.0f deg/s%s\n", name,
                  cmd.forward_m_s, cmd.left_m_s, cmd.turn_rad_s * kDeg,
                  t.forward_m / std::max(t.seconds, 0.02), t.left_m / std::max(t.seconds, 0.02),
                  t.turn_rad / std::max(t.seconds, 0.02) * kDeg, t.fell ? ", FELL" : "");
    }
    // The same turns on the spot after a walk and a stop, as the approach to a kick turns at
    // the ball: the lateral rocking a walk leaves can lock the turn's steps out of phase, and
    // the turn then realizes a fraction of its rate.
    for (const double sign : {1.0, -1.0}) {
      std::printf("%-16s", sign > 0 ? "walk, turn left" : "walk, turn right");
      int slow = 0;
      for (const double speed : {0.05, 0.15, 0.3, 0.6})
        for (const double before_s : {0.6, 1.5, 3.0}) {
          const Trial t = walk(robot, base, {0, 0, sign * max.turn_rad_s}, 5,
                               {.from_spawn = true, .before = {speed, 0, 0}, .before_s = before_s});
          const double rate = t.turn_rad / std::max(t.seconds, 0.02) * kDeg;
          slow += t.fell || std::abs(rate) < 20;
          std::printf(" %.0f%s", rate, t.fell ? "(FELL)" : "");
        }
      std::printf(" deg/s after walks of 0.05-0.6 m/s for 0.6-3 s; %d of 12 under 20 deg/s or fell\n", slow);
    }
    return 0;
  }
  if (check > 0) {
    const behaviors::WalkEngine engine(agent::ForwardKinematics(robot.player().model()), base);
    const auto max = engine.max_speed();
    int falls = 0;
    double metres = 0;
    for (int i = 0; i < check; ++i) {
      const double head = base.head.scan_period_s * i / check;
      const Trial a = walk(robot, base, {max.forward_m_s, 0, 0}, 10,
                           {.steer = true, .from_spawn = true, .head_phase_s = head});
      const Trial b = walk(robot, base, {max.forward_m_s, 0, 0.5 * engine.walking_turn_rad_s()}, 10,
                           {.head_phase_s = head});
      const Trial c =
          walk(robot, base, {}, 10, {.head_phase_s = head, .changes_seed = 1000u + static_cast<unsigned>(i)});
      falls += a.fell + b.fell + c.fell;
      metres += a.forward_m;
      std::printf("check %d: straight %.3f m/s%s, curve %s, changing commands %s\n", i, a.forward_m / 10,
                  a.fell ? " FELL" : "", b.fell ? "FELL" : "ok", c.fell ? "FELL" : "ok");
    }
    std::printf("check: %d falls in %d walks of 10 s; straight %.3f m/s on average\n", falls, 3 * check,
                metres / (10.0 * check));
    return falls > 0 ? 1 : 0;
  }
  bench::CmaEs cma(encode(base), sigma, seed);
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x = cma.mean();
  {
    Trial t;
    best = score(robot, base, seconds, &t);
    std::printf("start: score %.3f (straight %.3f m/s%s)\n", best, t.forward_m / seconds, t.fell ? ", fell" : "");
  }
  for (int g = 0; g < generations; ++g) {
    const auto xs = cma.ask();
    std::vector<double> scores;
    for (const auto& x : xs) {
      scores.push_back(score(robot, decode(base, x), seconds));
      if (scores.back() > best) {
        best = scores.back();
        best_x = x;
        if (!out.empty()) write_params(decode(base, x), type, out);  // a stopped run keeps its best
      }
    }
    cma.tell(xs, scores);
    std::printf("gen %3d: best of gen %.3f, best %.3f, sigma %.3f\n", g, *std::max_element(scores.begin(), scores.end()),
                best, cma.sigma());
    std::fflush(stdout);
  }
  Trial t;
  const SkillParams p = decode(base, best_x);
  score(robot, p, 10, &t);
  std::printf("best: score %.3f; 10 s straight: %.3f m/s, drift %.2f m, turn %.1f deg%s\n", best, t.forward_m / 10,
              t.left_m, t.turn_rad * kDeg, t.fell ? ", fell" : "");
  for (const auto& k : knobs()) {
    SkillParams copy = p;
    std::printf("  %s@%s = %.4g\n", k.element, k.attribute, k.field(copy) * k.file_scale);
  }
  if (!out.empty()) {
    write_params(p, type, out);
    std::printf("written to %s\n", out.c_str());
  }
  return 0;
}
