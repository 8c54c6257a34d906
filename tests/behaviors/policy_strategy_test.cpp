// A policy file drives a player on the in-process stand-in: the decisions are the ones the
// network's most likely action maps to, held between decision points as the training
// environment holds them, its messages are said, and a policy made for another observation
// layout or team is refused.
#include "behaviors/team/policy_strategy.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "agent/decision/observation.hpp"
#include "learning/policy/policy_file.hpp"
#include "solo_robot.hpp"

namespace ssl::behaviors {
namespace {

namespace fs = std::filesystem;
using agent::BehaviourId;

constexpr int kTeam = 3;
constexpr int kActions = kTeam + 2;
constexpr int kMessage = 2;
constexpr int kInputs = agent::kObservationSize + (kTeam - 1) * kMessage;
constexpr float kGain = 20.0f;
constexpr float kOtherBias = -5.0f;

class ScratchDir {
 public:
  ScratchDir() : path_(fs::temp_directory_path() / ("ssl_policy_player_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A one-layer actor that stands on our half (self x < 0) and walks to its formation position on
// theirs (logits ±20 x_self), with a constant communicator: tanh(0.5), tanh(-0.5).
learning::PolicyFile synthetic_policy(std::uint32_t observation_version = agent::kObservationVersion) {
  learning::PolicyFile f;
  f.env_name = "ssl/test";
  f.observation_version = observation_version;
  f.observation_size = agent::kObservationSize;
  f.senders = kTeam - 1;
  f.message_size = kMessage;
  f.actions = kActions;
  f.actor.shape = learning::MlpShape(kInputs, {{kActions, learning::Activation::kLinear}});
  f.actor.params.assign(f.actor.shape.parameter_count(), 0.0f);
  const std::size_t w = static_cast<std::size_t>(kInputs) * kActions;  // W is column-major, actions × inputs
  f.actor.params[0 * kActions + 0] = -kGain;                            // stand   <- -20 self_x
  f.actor.params[0 * kActions + 4] = kGain;                             // formation <- 20 self_x
  for (int a : {1, 2, 3}) f.actor.params[w + static_cast<std::size_t>(a)] = kOtherBias;
  learning::PolicyNetwork comm{learning::MlpShape(agent::kObservationSize, {{4, learning::Activation::kRelu},
                                                                            {kMessage, learning::Activation::kTanh}}),
                               {}};
  comm.params.assign(comm.shape.parameter_count(), 0.0f);
  comm.params[comm.params.size() - 2] = 0.5f;
  comm.params[comm.params.size() - 1] = -0.5f;
  f.communicator = std::move(comm);
  return f;
}

// The action the synthetic network prefers, worked out by hand (nullopt within a hair of a tie).
std::optional<int> expected_action(const std::vector<float>& obs) {
  const double x = obs[0];
  std::array<double, kActions> logits{-kGain * x, kOtherBias, kOtherBias, kOtherBias, kGain * x};
  std::array<double, kActions> sorted = logits;
  std::sort(sorted.begin(), sorted.end());
  if (sorted[kActions - 1] - sorted[kActions - 2] < 1e-3) return std::nullopt;
  return static_cast<int>(std::max_element(logits.begin(), logits.end()) - logits.begin());
}

TEST(PolicyStrategy, DrivesAPlayerWithTheNetworksMostLikelyActions) {
  ScratchDir dir;
  const auto path = dir.path() / "synthetic.pol";
  ASSERT_TRUE(learning::write_policy_file(path, synthetic_policy()));
  const Formation& formation = default_formation();
  auto loaded = PolicyStrategy::load(path, formation, {kTeam, false, 1, DecisionClock{10, 100}});
  ASSERT_TRUE(loaded) << loaded.error();
  auto strategy = std::make_shared<PolicyStrategy>(std::move(*loaded));
  EXPECT_EQ(strategy->comm_layout().values, kMessage);

  int checked = 0, mismatched = 0, calls = 0, chosen = 0;
  std::array<int, kActions> taken{};
  testing::SoloRobot robot(0, Decider{}, testing::quiet_sim(), strategy->comm_layout());
  robot.player().set_decider([&](const agent::WorldState& w) {
    const int before = strategy->decisions();
    const agent::Decision d = strategy->decide(w, robot.player().registry().status());
    if (w.game.team_play_mode != agent::TeamPlayMode::kPlayOn) return d;
    ++calls;
    // Held or new, the decision is the action in force made from the current world.
    const agent::Decision held = agent::decision_for(strategy->actions(), strategy->last_action(), w,
                                                     formation.position(w.game.unum, w.ball.position));
    if (d.behaviour != held.behaviour || (d.target.position - held.target.position).norm() > 1e-12) ++mismatched;
    if (strategy->decisions() == before) return d;
    ++chosen;
    const auto obs = agent::build_observation(w).features;
    if (const auto a = expected_action(obs)) {
      ++checked;
      ++taken[static_cast<std::size_t>(*a)];
      if (strategy->last_action() != *a) ++mismatched;
    }
    return d;
  });
  robot.trainer(server_bridge::trainer::play_mode(server_bridge::PlayMode::kPlayOn));
  int says = 0;
  double worst_message = 0;
  auto run = [&](int cycles) {
    for (int i = 0; i < cycles; ++i) {
      robot.cycle();
      const auto& say = robot.last_action().say;
      if (!say) continue;
      const auto m = agent::decode_team_message(*say, strategy->comm_layout(), robot.player().world().game.game_time_s);
      ASSERT_TRUE(m) << *say;
      ASSERT_EQ(m->comm.size(), static_cast<std::size_t>(kMessage));
      worst_message = std::max({worst_message, std::abs(m->comm[0] - std::tanh(0.5)), std::abs(m->comm[1] + std::tanh(0.5))});
      ++says;
    }
  };
  robot.place(3, 0, 0);
  run(150);
  const BehaviourId on_their_half = robot.player().last_decision().behaviour;
  robot.place(-3, 0, 0);
  run(150);
  const BehaviourId on_our_half = robot.player().last_decision().behaviour;
  std::printf("policy player: %d decision points, %d decisions (%d checked, %d mismatched); stand %d, formation %d; "
              "%d says, message error %.4f\n",
              calls, chosen, checked, mismatched, taken[0], taken[4], says, worst_message);
  EXPECT_GT(checked, 5);
  EXPECT_EQ(mismatched, 0);
  // A walk is a decision point on every cycle, but a decision lasts at least 10 of them.
  EXPECT_GT(calls, 3 * chosen);
  EXPECT_LE(chosen, 300 / strategy->clock().min_cycles + 2);
  EXPECT_GT(taken[4], 0);
  EXPECT_GT(taken[0], 0);
  EXPECT_EQ(on_their_half, BehaviourId::kWalkTo);
  EXPECT_EQ(on_our_half, BehaviourId::kStand);
  EXPECT_GT(says, 0);
  EXPECT_LT(worst_message, 1.0 / 63 + 1e-6);  // one 6-bit step
}

// A world in PlayOn where the synthetic network prefers the formation walk (x > 0) or
// standing (x < 0).
agent::WorldState world_at(int cycle, double self_x, agent::TeamPlayMode mode = agent::TeamPlayMode::kPlayOn) {
  agent::WorldState w;
  w.cycle = cycle;
  w.game.unum = 2;
  w.game.team_play_mode = mode;
  w.self.pose.position = {self_x, 1.0};
  w.self.localized = true;
  w.ball.position = {0.5, -1.0};
  return w;
}

// The synthetic policy in a strategy with the given decision lengths.
core::Expected<PolicyStrategy, std::string> strategy_with_clock(int min_cycles, int max_cycles) {
  auto p = learning::Policy::from_file(synthetic_policy());
  if (!p) return core::Unexpected(p.error().message);
  PolicyStrategyOptions options;
  options.team_size = kTeam;
  options.decision_clock = DecisionClock{min_cycles, max_cycles};
  return PolicyStrategy::from_policy(std::move(*p), default_formation(), options);
}

TEST(PolicyStrategy, HoldsAnActionUntilTheClockSaysADecisionIsDue) {
  auto made = strategy_with_clock(10, 100);
  ASSERT_TRUE(made) << made.error();
  PolicyStrategy& s = *made;
  constexpr int kWalk = 4, kStand = 0;

  // The first decision in PlayOn is due whatever the behaviour reports; a decision made anew
  // is fresh (a finished behaviour it picks again starts again), a held one is not.
  const agent::Decision first = s.decide(world_at(500, 3.0), Status::kRunning);
  EXPECT_EQ(first.behaviour, BehaviourId::kWalkTo);
  EXPECT_TRUE(first.fresh);
  EXPECT_FALSE(s.decide(world_at(501, 3.0), Status::kRunning).fresh);
  EXPECT_EQ(s.last_action(), kWalk);
  EXPECT_EQ(s.decisions(), 1);
  // The network now prefers standing, but the walk is held: a done behaviour before the
  // shortest decision, and a running (abortable) one after it, are no reason to decide.
  for (int c = 502; c < 510; ++c) EXPECT_EQ(s.decide(world_at(c, -3.0), Status::kDone).behaviour, BehaviourId::kWalkTo);
  for (int c = 510; c < 550; ++c) EXPECT_EQ(s.decide(world_at(c, -3.0), Status::kRunning).behaviour, BehaviourId::kWalkTo);
  EXPECT_EQ(s.decisions(), 1);
  // Held, the action is made into a Decision from the current world: the formation position
  // follows the ball.
  agent::WorldState moved = world_at(550, -3.0);
  moved.ball.position = {-6.0, 4.0};
  const agent::Decision retargeted = s.decide(moved, Status::kRunning);
  EXPECT_EQ(retargeted.behaviour, BehaviourId::kWalkTo);
  EXPECT_LT((retargeted.target.position - default_formation().position(2, moved.ball.position)).norm(), 1e-12);
  // Done after the shortest decision: decided again, and now it stands.
  EXPECT_EQ(s.decide(world_at(551, -3.0), Status::kDone).behaviour, BehaviourId::kStand);
  EXPECT_EQ(s.last_action(), kStand);
  EXPECT_EQ(s.decisions(), 2);
  // Still running at the longest decision: decided again all the same.
  for (int c = 552; c < 651; ++c) EXPECT_EQ(s.decide(world_at(c, 3.0), Status::kRunning).behaviour, BehaviourId::kStand);
  EXPECT_EQ(s.decide(world_at(651, 3.0), Status::kRunning).behaviour, BehaviourId::kWalkTo);
  EXPECT_EQ(s.decisions(), 3);
  // The set-up code takes over before the kick-off; back in PlayOn the first decision is due
  // at once, however short the held one was.
  s.decide(world_at(652, 3.0, agent::TeamPlayMode::kBeforeKickOff), Status::kRunning);
  EXPECT_EQ(s.decisions(), 3);
  EXPECT_EQ(s.decide(world_at(653, -3.0), Status::kRunning).behaviour, BehaviourId::kStand);
  EXPECT_EQ(s.decisions(), 4);
  // So is the first one after any other change of play mode.
  EXPECT_EQ(s.decide(world_at(654, 3.0, agent::TeamPlayMode::kOurKickOff), Status::kRunning).behaviour,
            BehaviourId::kWalkTo);
  EXPECT_EQ(s.decisions(), 5);
}

TEST(PolicyStrategy, RefusesDecisionLengthsThatMakeNoSense) {
  auto made = strategy_with_clock(50, 20);
  ASSERT_FALSE(made);
  EXPECT_NE(made.error().find("decision cycles"), std::string::npos) << made.error();
}

TEST(PolicyStrategy, DecidesByTheLengthsThePolicyWasTrainedWithUnlessTold) {
  learning::PolicyFile f = synthetic_policy();
  f.experiment_xml = R"(<experiment name="p" seed="1"><env name="soccer/passing">
    <param name="min_decision_cycles" value="7"/><param name="max_decision_cycles" value="70"/></env></experiment>)";
  PolicyStrategyOptions options;
  options.team_size = kTeam;
  auto p = learning::Policy::from_file(f);
  ASSERT_TRUE(p) << p.error().message;
  auto trained = PolicyStrategy::from_policy(*p, default_formation(), options);
  ASSERT_TRUE(trained) << trained.error();
  EXPECT_EQ(trained->clock().min_cycles, 7);
  EXPECT_EQ(trained->clock().max_cycles, 70);
  options.decision_clock = DecisionClock{10, 1000};
  auto told = PolicyStrategy::from_policy(*p, default_formation(), options);
  ASSERT_TRUE(told) << told.error();
  EXPECT_EQ(told->clock().max_cycles, 1000);

  // Saved and loaded, the file keeps what it was trained with; a broken experiment is refused.
  ScratchDir dir;
  ASSERT_TRUE(learning::write_policy_file(dir.path() / "trained.pol", f));
  options.decision_clock.reset();
  auto loaded = PolicyStrategy::load(dir.path() / "trained.pol", default_formation(), options);
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(loaded->clock().max_cycles, 70);
  f.experiment_xml = "<experiment><env>";
  ASSERT_TRUE(learning::write_policy_file(dir.path() / "broken.pol", f));
  auto broken = PolicyStrategy::load(dir.path() / "broken.pol", default_formation(), options);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().find("broken.pol"), std::string::npos) << broken.error();
}

TEST(PolicyStrategy, RefusesAPolicyForAnotherObservationLayoutOrTeam) {
  ScratchDir dir;
  const auto path = dir.path() / "other_version.pol";
  ASSERT_TRUE(learning::write_policy_file(path, synthetic_policy(agent::kObservationVersion + 1)));
  auto r = PolicyStrategy::load(path, default_formation(), {kTeam, false, 1, std::nullopt});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("observation layout version"), std::string::npos) << r.error();

  const auto unknown = dir.path() / "unknown_version.pol";
  ASSERT_TRUE(learning::write_policy_file(unknown, synthetic_policy(learning::kUnknownObservationVersion)));
  r = PolicyStrategy::load(unknown, default_formation(), {kTeam, false, 1, std::nullopt});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("unknown in the file"), std::string::npos) << r.error();

  const auto good = dir.path() / "good.pol";
  ASSERT_TRUE(learning::write_policy_file(good, synthetic_policy()));
  r = PolicyStrategy::load(good, default_formation(),
                           {11, false, 1, std::nullopt});  // 13 actions for 11 players
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("action count is 5 in the file, 13 here"), std::string::npos) << r.error();

  r = PolicyStrategy::load(dir.path() / "missing.pol", default_formation(), {kTeam, false, 1, std::nullopt});
  ASSERT_FALSE(r);
}

}  // namespace
}  // namespace ssl::behaviors
