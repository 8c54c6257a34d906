#include "envs/poc/traffic.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "envs/poc/traffic_heuristic.hpp"

namespace ssl::envs::poc {
namespace {

// Every car parked off the map except those a test places.
TrafficState parked_state(const Traffic& env) {
  TrafficState s;
  s.cars.assign(static_cast<std::size_t>(env.spec().num_agents), TrafficCar{20, 20, true, false});
  return s;
}

using Row7 = Eigen::Matrix<float, 1, 7>;

std::vector<int> all(int n, int action) { return std::vector<int>(static_cast<std::size_t>(n), action); }

TEST(Traffic, SpecFollowsEnvsMd) {
  Traffic env;
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.num_agents, 40);
  EXPECT_EQ(s.observation_size, 4);
  EXPECT_EQ(s.num_actions, 2);
  EXPECT_EQ(s.central_observation_size, 7);
  EXPECT_EQ(s.num_senders, 3);
  EXPECT_EQ(s.reward_kind, RewardKind::kPerAgent);
  EXPECT_EQ(env.border(), 20);
}

TEST(Traffic, LanesGetFourThreeThreeCars) {
  std::vector<int> count(12, 0);
  for (int i = 0; i < 40; ++i) ++count[static_cast<std::size_t>(Traffic::lane_of(i, 40, 6))];
  EXPECT_EQ(count, (std::vector<int>{4, 3, 3, 4, 3, 3, 4, 3, 3, 4, 3, 3}));
}

TEST(Traffic, ResetQueuesCarsBehindTheEdgeOfTheirLane) {
  Traffic env;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const TimeStep& ts = env.reset(seed);
    const auto& cars = env.state().cars;
    for (int i = 0; i < 40; ++i) {
      const TrafficCar& c = cars[static_cast<std::size_t>(i)];
      const int lane = Traffic::lane_of(i, 40, 6);
      EXPECT_EQ(c.horizontal, lane < 6);
      const int road = 2 + 3 * (lane % 6);
      EXPECT_EQ(c.horizontal ? c.y : c.x, road);
      const int along = c.horizontal ? c.x : c.y;
      const bool first = i == 0 || Traffic::lane_of(i - 1, 40, 6) != lane;
      if (first) {
        EXPECT_EQ(along, 0);
        // Alone at the edge: nobody before, after or crossing.
        EXPECT_EQ(Eigen::RowVector4f(ts.observations.row(i)).tail(3), Eigen::RowVector3f(-1, -1, -1));
      } else {
        const TrafficCar& prev = cars[static_cast<std::size_t>(i - 1)];
        EXPECT_LT(along, prev.horizontal ? prev.x : prev.y);
        EXPECT_EQ(Eigen::RowVector4f(ts.observations.row(i)), Eigen::RowVector4f(0, -1, -1, -1));
      }
    }
  }
}

// Two cars meet at the crossing (2,2): car 0 goes straight from (1,2), car 1 turns from
// (2,1). Both want (3,2); car 0 (same x+y, lower index) moves first and car 1 pays -5, a
// collision since the blocker moved this very step.
TEST(Traffic, HandWorkedConflictAtACrossing) {
  Traffic env;
  env.reset(1);
  TrafficState s = parked_state(env);
  s.cars[0] = TrafficCar{1, 2, true, false};
  s.cars[1] = TrafficCar{2, 1, false, true};
  env.set_state(s);
  const TimeStep& before = env.last();
  EXPECT_EQ(before.delivery(0, Traffic::kCrossing), 1);
  EXPECT_EQ(before.delivery(1, Traffic::kCrossing), 0);
  EXPECT_EQ(before.delivery(0, Traffic::kAfter), -1);
  EXPECT_EQ(Eigen::RowVector4f(before.observations.row(0)), Eigen::RowVector4f(-1, -1, -1, 1));
  EXPECT_EQ(Eigen::RowVector4f(before.observations.row(1)), Eigen::RowVector4f(1, -1, -1, 1));
  const TimeStep& ts = env.step(all(40, Traffic::kGo));
  EXPECT_EQ(env.state().cars[0].x, 3);
  EXPECT_EQ(env.state().cars[0].y, 2);
  EXPECT_EQ(env.state().cars[1].x, 2);
  EXPECT_EQ(env.state().cars[1].y, 1);
  EXPECT_FLOAT_EQ(ts.rewards(0), 0.1F);
  EXPECT_FLOAT_EQ(ts.rewards(1), -5.0F);
  EXPECT_FLOAT_EQ(ts.rewards(5), 0.1F);  // parked cars still earn the default
  EXPECT_FLOAT_EQ(ts.metrics(Traffic::kCollisions), 1);
}

// The original's rule resolves the same meeting: the straight car yields to the turning one,
// which lands on (3,2) and drives on along +x.
TEST(Traffic, TheHeuristicGivesTurningCarsPriority) {
  Traffic env;
  env.reset(1);
  TrafficState s = parked_state(env);
  s.cars[0] = TrafficCar{1, 2, true, false};
  s.cars[1] = TrafficCar{2, 1, false, true};
  env.set_state(s);
  TrafficHeuristic rule(40);
  std::vector<int> actions(40);
  rule.act(env.last(), actions);
  EXPECT_EQ(actions[0], Traffic::kStop);
  EXPECT_EQ(actions[1], Traffic::kGo);
  const TimeStep& ts = env.step(actions);
  EXPECT_EQ(env.state().cars[1].x, 3);
  EXPECT_EQ(env.state().cars[1].y, 2);
  EXPECT_TRUE(env.state().cars[1].horizontal);
  EXPECT_FLOAT_EQ(ts.rewards(0), -0.5F);
  EXPECT_FLOAT_EQ(ts.rewards(1), 0.1F);
  EXPECT_FLOAT_EQ(ts.metrics(Traffic::kStalls), 1);
  EXPECT_FLOAT_EQ(ts.metrics(Traffic::kCollisions), 0);
}

TEST(Traffic, StraightJumpsTheCrossingCellAndTurningChangesRoad) {
  Traffic env;
  env.reset(1);
  TrafficState s = parked_state(env);
  s.cars[0] = TrafficCar{4, 5, true, false};   // approach to (5,5), straight
  s.cars[1] = TrafficCar{10, 7, false, true};  // approach to (10,8), turning
  env.set_state(s);
  env.step(all(40, Traffic::kGo));
  EXPECT_EQ(env.state().cars[0].x, 6);
  EXPECT_EQ(env.state().cars[0].y, 5);
  EXPECT_EQ(env.state().cars[1].x, 11);
  EXPECT_EQ(env.state().cars[1].y, 8);
  EXPECT_TRUE(env.state().cars[1].horizontal);
  // Just past the crossing, "before" is two cells back: (4,5) for car 0, empty now.
  const TimeStep& ts = env.last();
  EXPECT_EQ(ts.delivery(0, Traffic::kBefore), -1);
  s = env.state();
  s.cars[2] = TrafficCar{4, 5, true, false};
  env.set_state(s);
  EXPECT_EQ(env.last().delivery(0, Traffic::kBefore), 2);
  EXPECT_EQ(env.last().delivery(2, Traffic::kAfter), 0);
}

TEST(Traffic, BlockedAndStoppingCarsPay) {
  Traffic env;
  env.reset(1);
  TrafficState s = parked_state(env);
  s.cars[0] = TrafficCar{3, 2, true, false};  // plain cell, car 1 ahead
  s.cars[1] = TrafficCar{4, 2, true, false};  // stops
  s.cars[2] = TrafficCar{6, 2, true, true};   // goes, plain cell
  env.set_state(s);
  std::vector<int> actions = all(40, Traffic::kGo);
  actions[1] = Traffic::kStop;
  const TimeStep& ts = env.step(actions);
  EXPECT_FLOAT_EQ(ts.rewards(0), -1.0F);
  EXPECT_FLOAT_EQ(ts.rewards(1), -0.5F);  // stopping at an approach is a stall
  EXPECT_FLOAT_EQ(ts.rewards(2), 0.1F);
  EXPECT_FLOAT_EQ(ts.metrics(Traffic::kStalls), 1);
  EXPECT_EQ(env.state().cars[0].x, 3);
  EXPECT_EQ(env.state().cars[2].x, 7);
}

TEST(Traffic, CarsBeforeTheEdgeRollOnWhateverTheyChoose) {
  Traffic env;
  env.reset(1);
  TrafficState s = parked_state(env);
  s.cars[0] = TrafficCar{0, 2, true, false};
  s.cars[1] = TrafficCar{-1, 2, true, false};
  s.cars[2] = TrafficCar{-3, 2, true, false};
  env.set_state(s);
  const TimeStep& ts = env.step(all(40, Traffic::kStop));
  EXPECT_EQ(env.state().cars[0].x, 1);
  EXPECT_EQ(env.state().cars[1].x, 0);
  EXPECT_EQ(env.state().cars[2].x, -2);
  EXPECT_FLOAT_EQ(ts.rewards(0), 0.1F);
  EXPECT_FLOAT_EQ(ts.rewards(2), 0.1F);
}

// x = 19 approaches the border as if it were a crossing (a3c3.md quirk 13): straight jumps to
// 21. The car is parked the next step, and the episode ends at the start of the step after.
TEST(Traffic, LeavingParkingAndTheEnd) {
  Traffic env;
  env.reset(1);
  TrafficState s = parked_state(env);
  s.cars[0] = TrafficCar{19, 2, true, false};
  s.cars[1] = TrafficCar{19, 5, true, true};
  env.set_state(s);
  EXPECT_EQ(Eigen::RowVector4f(env.last().observations.row(0)), Eigen::RowVector4f(-1, -1, -1, -1));
  const TimeStep& t1 = env.step(all(40, Traffic::kGo));
  EXPECT_EQ(env.state().cars[0].x, 21);
  EXPECT_EQ(env.state().cars[1].x, 20);
  EXPECT_EQ(env.state().cars[1].y, 6);
  EXPECT_FALSE(t1.terminated);
  EXPECT_EQ(Eigen::RowVector4f(t1.observations.row(0)), Eigen::RowVector4f(0, -1, -1, -1));
  const TimeStep& t2 = env.step(all(40, Traffic::kGo));
  EXPECT_EQ(env.state().cars[0].x, 20);
  EXPECT_EQ(env.state().cars[0].y, 20);
  EXPECT_FALSE(t2.terminated);
  const TimeStep& t3 = env.step(all(40, Traffic::kGo));
  EXPECT_TRUE(t3.terminated);
  EXPECT_FLOAT_EQ(t3.team_reward, 4.0F);  // 40 cars x 0.1
}

TEST(Traffic, CentralStateFixedAndOriginal) {
  Traffic fixed_env;
  Traffic original_env(TrafficConfig{40, 6, 500, true});
  for (Traffic* env : {&fixed_env, &original_env}) {
    env->reset(1);
    TrafficState s = parked_state(*env);
    s.cars[39].turn = true;                      // what a lookup of id -1 reads
    s.cars[0] = TrafficCar{1, 2, true, false};  // straight, at the approach
    s.cars[1] = TrafficCar{2, 1, false, true};  // crossing, turning
    s.cars[2] = TrafficCar{0, 2, true, false};  // before car 0
    env->set_state(s);
  }
  // Car 0: before = 2, after = none, crossing = 1.
  Row7 fixed;
  fixed << -1, 1, -1, -1, 0, 1, 1;
  EXPECT_EQ(Row7(fixed_env.last().central_observations.row(0)), fixed);
  // The original: raw ids, and the missing "after" reads the last car's turn.
  Row7 original;
  original << -1, 2, -1, -1, 1, 1, 1;
  EXPECT_EQ(Row7(original_env.last().central_observations.row(0)), original);
  // Car 1 has no "before": the original guard zeroes all three turn flags.
  Row7 unguarded;
  unguarded << 1, -1, 0, -1, 0, 0, 0;
  EXPECT_EQ(Row7(original_env.last().central_observations.row(1)), unguarded);
}

TEST(Traffic, MessagesComeFromCurrentNeighboursOnly) {
  Traffic env;
  env.reset(1, 1);
  TrafficState s = parked_state(env);
  s.cars[0] = TrafficCar{7, 8, true, false};
  s.cars[1] = TrafficCar{8, 7, false, false};
  env.set_state(s);
  AgentMatrix sent = AgentMatrix::Zero(40, 1);
  for (int i = 0; i < 40; ++i) sent(i, 0) = static_cast<float>(i + 1);
  std::vector<int> stop = all(40, Traffic::kStop);
  const TimeStep& ts = env.step(stop, sent);
  // Both stopped at the approaches of (8,8): each hears only the other, in the crossing slot.
  EXPECT_FLOAT_EQ(ts.received_messages(0, Traffic::kCrossing), 2);
  EXPECT_FLOAT_EQ(ts.received_messages(1, Traffic::kCrossing), 1);
  EXPECT_FLOAT_EQ(ts.received_messages(0, Traffic::kBefore), 0);
  EXPECT_FLOAT_EQ(ts.received_messages(5, Traffic::kCrossing), 0);
}

TEST(Traffic, AlwaysGoClearsTheMapInAboutThirtyTwoSteps) {
  Traffic env;
  double steps = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const TimeStep* ts = &env.reset(seed);
    while (!ts->done()) ts = &env.step(all(40, Traffic::kGo));
    EXPECT_TRUE(ts->terminated);
    steps += ts->step_index;
  }
  EXPECT_NEAR(steps / 50, 32, 4);
}

}  // namespace
}  // namespace ssl::envs::poc
