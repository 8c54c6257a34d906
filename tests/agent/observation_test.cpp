#include "agent/decision/observation.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "agent/decision/decision.hpp"
#include "agent/world/world_model.hpp"
#include "golden.hpp"

namespace ssl::agent {
namespace {

TEST(Observation, LayoutAndValues) {
  WorldState w;
  w.game.unum = 2;
  w.game.team_play_mode = TeamPlayMode::kOurKickIn;
  w.game.game_time_s = 10;
  w.self.pose = {{-3, 2}, std::numbers::pi / 2};
  w.ball.known = true;
  w.ball.last_seen_s = 10;
  w.ball.position = {0, 2};
  w.ball.rest_position = {1.5, 2};
  w.teammates[0] = {{-10, 0}, 5, true, false};  // unum 1, 5 s old
  w.opponents[10] = {{3, 2}, 10, true, false};
  const Observation o = build_observation(w);
  EXPECT_EQ(o.version, kObservationVersion);
  ASSERT_EQ(o.features.size(), static_cast<std::size_t>(kObservationSize));
  ASSERT_EQ(observation_feature_names().size(), o.features.size());
  const auto& n = observation_feature_names();
  auto at = [&](const std::string& name) {
    return o.features[static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin())];
  };
  EXPECT_FLOAT_EQ(at("self_x"), -3.0f / 15);
  EXPECT_NEAR(at("self_cos_heading"), 0, 1e-7);
  EXPECT_FLOAT_EQ(at("self_sin_heading"), 1);
  EXPECT_FLOAT_EQ(at("self_ball_distance"), 3.0f / 30);
  EXPECT_FLOAT_EQ(at("ball_rest_x"), 1.5f / 15);
  EXPECT_FLOAT_EQ(at("our_set_piece"), 1);
  EXPECT_FLOAT_EQ(at("play_on"), 0);
  // Teammate slots skip ourselves: mate1 is unum 1, mate2 is unum 3.
  EXPECT_FLOAT_EQ(at("mate1_x"), -10.0f / 15);
  EXPECT_NEAR(at("mate1_ball_distance"), std::hypot(10, 2) / 30, 1e-6);
  EXPECT_NEAR(at("mate1_confidence"), std::exp(-1.0), 1e-6);
  EXPECT_FLOAT_EQ(at("mate2_confidence"), 0);
  EXPECT_FLOAT_EQ(at("opp11_x"), 3.0f / 15);
  EXPECT_FLOAT_EQ(at("opp11_ball_distance"), 3.0f / 30);
  EXPECT_FLOAT_EQ(at("opp11_confidence"), 1);
}

TEST(Observation, ComesFromTheWorldModelNotFromGroundTruth) {
  auto p = testing::golden_percept("see_groundtruth_mypos_myorien_ballpos");
  WorldModel a(server_bridge::nao_model(0), "TeamA");
  const Observation oa = build_observation(a.update(p));
  p.vision->my_position_m = Eigen::Vector3d(7, 7, 0.5);
  p.vision->ball_position_m = Eigen::Vector3d(-7, -7, 0);
  p.vision->my_orientation_rad = 2.0;
  WorldModel b(server_bridge::nao_model(0), "TeamA");
  EXPECT_EQ(oa.features, build_observation(b.update(p)).features);
}

TEST(Decision, NamesAndConstructors) {
  EXPECT_EQ(behaviour_name(BehaviourId::kKickTo), "kick_to");
  EXPECT_EQ(behaviour_name(BehaviourId::kBeam), "beam");
  const Decision d = Decision::kick_to({15, 0}, 0.8);
  EXPECT_EQ(d.behaviour, BehaviourId::kKickTo);
  EXPECT_EQ(d.target.position, Eigen::Vector2d(15, 0));
  EXPECT_EQ(Decision::stand().behaviour, BehaviourId::kStand);
}

}  // namespace
}  // namespace ssl::agent
