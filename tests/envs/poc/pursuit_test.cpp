#include "envs/poc/pursuit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "envs/poc/pursuit_prey.hpp"

namespace ssl::envs::poc {
namespace {

constexpr std::array<int, 4> kAllStay = {kStay, kStay, kStay, kStay};

// Window index of offset (ox, oy) and channel c for the 5x5 window (envs.md 3.3: x-major,
// then y, then channel).
int window_index(int ox, int oy, int c) { return ((ox + 2) * 5 + (oy + 2)) * 2 + c; }

TEST(Pursuit, SpecFollowsEnvsMd) {
  Pursuit env;
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.num_agents, 4);
  EXPECT_EQ(s.observation_size, 52);
  EXPECT_EQ(s.central_observation_size, 16);
  EXPECT_EQ(s.num_senders, 3);
  EXPECT_EQ(s.reward_kind, RewardKind::kTeam);
  EXPECT_EQ(s.metric_names, (std::vector<std::string>{"time_chasing", "captures", "collisions"}));
}

TEST(Pursuit, ResetPlacesEveryoneOnDistinctCells) {
  Pursuit env;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    env.reset(seed);
    std::set<std::pair<int, int>> cells;
    for (const Cell& c : env.state().predators) cells.insert({c.x, c.y});
    for (const Cell& c : env.state().prey) cells.insert({c.x, c.y});
    EXPECT_EQ(cells.size(), 8U);
  }
}

TEST(Pursuit, WindowLayoutAndCentralInput) {
  Pursuit env;
  env.reset(1);
  env.set_state({{Cell{8, 8}, Cell{10, 8}, Cell{0, 0}, Cell{16, 16}}, {Cell{8, 9}, Cell{15, 16}}});
  const TimeStep& ts = env.last();
  EXPECT_FLOAT_EQ(ts.observations(0, window_index(0, 0, 0)), 1);  // itself
  EXPECT_FLOAT_EQ(ts.observations(0, window_index(2, 0, 0)), 1);  // predator 1
  EXPECT_FLOAT_EQ(ts.observations(0, window_index(0, 1, 1)), 1);  // the prey
  EXPECT_FLOAT_EQ(ts.observations(0, 50), 0);                     // x - 8
  EXPECT_FLOAT_EQ(ts.observations(0, 51), 0);                     // y - 8
  EXPECT_FLOAT_EQ(ts.observations.row(0).head(50).sum(), 3);
  // Predator 3 at (16,16) sees across the wrap: predator 2 at (0,0) is at offset (+1,+1),
  // the prey at (15,16) at (-1, 0).
  EXPECT_FLOAT_EQ(ts.observations(3, window_index(1, 1, 0)), 1);
  EXPECT_FLOAT_EQ(ts.observations(3, window_index(-1, 0, 1)), 1);
  EXPECT_FLOAT_EQ(ts.observations(3, 50), 8);
  Eigen::RowVectorXf central(16);
  central << 8, 8, 10, 8, 0, 0, 16, 16, 8, 9, 15, 16, -1, -1, -1, -1;
  EXPECT_EQ(Eigen::RowVectorXf(ts.central_observations.row(2)), central);
}

TEST(PursuitPrey, StepsAwayAlongTheAxisOfSmallerSeparation) {
  Rng rng(1);
  const std::array<Cell, 1> p1 = {Cell{2, 4}};
  EXPECT_EQ(prey_move(Cell{5, 5}, p1, 17, rng), (Cell{5, 6}));  // d = (3, 1): along y
  const std::array<Cell, 1> p2 = {Cell{4, 2}};
  EXPECT_EQ(prey_move(Cell{5, 5}, p2, 17, rng), (Cell{6, 5}));  // d = (1, 3): along x
  const std::array<Cell, 1> p3 = {Cell{1, 16}};
  EXPECT_EQ(prey_move(Cell{16, 0}, p3, 17, rng), (Cell{16, 1}));  // torus d = (-2, 1): along y
}

TEST(PursuitPrey, RandomOnlyWhereTheRuleSaysSo) {
  std::set<std::pair<int, int>> along_zero;
  std::set<std::pair<int, int>> equal;
  std::set<std::pair<int, int>> tie;
  for (std::uint64_t s = 0; s < 64; ++s) {
    Rng rng(s);
    // d = (2, 0) across the wrap: along y, random sign.
    const std::array<Cell, 1> behind = {Cell{15, 5}};
    const Cell a = prey_move(Cell{0, 5}, behind, 17, rng);
    along_zero.insert({a.x, a.y});
    // d = (2, 2): random axis, away.
    const std::array<Cell, 1> diagonal = {Cell{3, 3}};
    const Cell b = prey_move(Cell{5, 5}, diagonal, 17, rng);
    equal.insert({b.x, b.y});
    // Two predators at distance 3: the lower index (d = (0, -3)) decides, so along x.
    const std::array<Cell, 2> two = {Cell{5, 8}, Cell{8, 5}};
    const Cell c = prey_move(Cell{5, 5}, two, 17, rng);
    tie.insert({c.x, c.y});
  }
  EXPECT_EQ(along_zero, (std::set<std::pair<int, int>>{{0, 4}, {0, 6}}));
  EXPECT_EQ(equal, (std::set<std::pair<int, int>>{{6, 5}, {5, 6}}));
  EXPECT_EQ(tie, (std::set<std::pair<int, int>>{{4, 5}, {6, 5}}));
  EXPECT_EQ(nearest_predator(Cell{5, 5}, std::array<Cell, 2>{Cell{5, 8}, Cell{8, 5}}, 17), 0);
}

// A predator walks onto a prey: +1 on top of the -0.5 step; the others flee by the rule and
// the remaining prey shift left in the central input.
TEST(Pursuit, HandWorkedCapture) {
  Pursuit env;
  env.reset(2);
  env.set_state({{Cell{0, 0}, Cell{5, 5}, Cell{10, 10}, Cell{15, 15}},
                 {Cell{1, 0}, Cell{3, 8}, Cell{8, 3}, Cell{12, 4}}});
  const std::array<int, 4> actions = {2, kStay, kStay, kStay};
  const TimeStep& ts = env.step(actions);
  EXPECT_FLOAT_EQ(ts.team_reward, 0.5F);
  EXPECT_FLOAT_EQ(ts.metrics(Pursuit::kCaptures), 1);
  EXPECT_FALSE(ts.terminated);
  // (3,8) flees (5,5) along x, (8,3) along y, (12,4) flees (5,5) (tie with (10,10), lower
  // index) along y.
  EXPECT_EQ(env.state().prey, (std::vector<Cell>{Cell{2, 8}, Cell{8, 2}, Cell{12, 3}}));
  EXPECT_FLOAT_EQ(ts.central_observations(0, 8), 2);
  EXPECT_FLOAT_EQ(ts.central_observations(0, 13), 3);
  EXPECT_FLOAT_EQ(ts.central_observations(0, 14), -1);
  EXPECT_FLOAT_EQ(ts.central_observations(0, 15), -1);
}

TEST(Pursuit, StackedPredatorsAreTeleportedAndPenalised) {
  Pursuit env;
  env.reset(3);
  env.set_state({{Cell{0, 0}, Cell{2, 0}, Cell{9, 9}, Cell{12, 12}},
                 {Cell{5, 14}, Cell{14, 5}}});
  const std::array<int, 4> actions = {2, 3, kStay, kStay};  // both onto (1, 0)
  const TimeStep& ts = env.step(actions);
  EXPECT_FLOAT_EQ(ts.metrics(Pursuit::kCollisions), 1);
  EXPECT_FLOAT_EQ(ts.metrics(Pursuit::kCaptures), 0);
  EXPECT_FLOAT_EQ(ts.team_reward, -1.0F);
  const PursuitState& s = env.state();
  EXPECT_EQ(s.predators[1], (Cell{1, 0}));  // the later index stays
  EXPECT_NE(s.predators[0], (Cell{1, 0}));  // the first is moved to a free cell
  EXPECT_EQ(std::count(s.predators.begin(), s.predators.end(), s.predators[0]), 1);

  env.set_state({{Cell{0, 0}, Cell{2, 0}, Cell{1, 1}, Cell{12, 12}}, {Cell{5, 14}}});
  const std::array<int, 4> three = {2, 3, 1, kStay};  // three onto (1, 0)
  EXPECT_FLOAT_EQ(env.step(three).team_reward, -1.5F);
}

// a3c3.md quirk 16: the last prey flees into a predator; it is caught (+1) but the episode
// only ends at the next step, which costs its -0.5.
TEST(Pursuit, LastPreyCaughtByFleeingEndsOneStepLater) {
  Pursuit env;
  env.reset(4);
  env.set_state({{Cell{4, 5}, Cell{5, 6}, Cell{5, 4}, Cell{12, 12}}, {Cell{5, 5}}});
  const TimeStep& ts = env.step(kAllStay);
  EXPECT_FLOAT_EQ(ts.team_reward, 0.5F);
  EXPECT_TRUE(env.state().prey.empty());
  EXPECT_FALSE(ts.terminated);
  const TimeStep& end = env.step(kAllStay);
  EXPECT_TRUE(end.terminated);
  EXPECT_FLOAT_EQ(end.team_reward, -0.5F);
}

TEST(Pursuit, NoTimeLimitOfItsOwnOnlyTheCap) {
  Pursuit env(PursuitConfig{17, 4, 4, 5, 100});
  env.reset(5);
  env.set_state({{Cell{0, 0}, Cell{0, 4}, Cell{0, 8}, Cell{0, 12}}, {Cell{8, 2}}});
  const TimeStep* ts = &env.last();
  while (!ts->done()) ts = &env.step(kAllStay);
  // Standing still, predators catch only a prey that flees into them; either way the
  // episode ends by capture or by the cap, never by a limit of its own before 100.
  EXPECT_TRUE(ts->terminated || (ts->truncated && ts->step_index == 100));
}

TEST(Pursuit, TimeChasingCountsWindowsWithFewPreyLeft) {
  Pursuit env;
  env.reset(6);
  env.set_state({{Cell{0, 0}, Cell{4, 4}, Cell{8, 8}, Cell{12, 12}}, {Cell{0, 3}, Cell{16, 9}}});
  // The prey at (0,3) flees (0,0) along x to (+-1, 3): |dy| = 3, out of every window.
  const TimeStep& far = env.step(kAllStay);
  EXPECT_FLOAT_EQ(far.metrics(Pursuit::kTimeChasing), 0);
  // Predator 0 to (0, 1): the prey flees along x to (+-2, 3), inside its window.
  const std::array<int, 4> up = {0, kStay, kStay, kStay};
  const TimeStep& near = env.step(up);
  EXPECT_FLOAT_EQ(near.metrics(Pursuit::kTimeChasing), 1);
}

}  // namespace
}  // namespace ssl::envs::poc
