#pragma once
// What a soccer scenario is, as data (the "model" half): where everyone starts, what the
// scripted opponents do, what is rewarded and when the episode ends. Passing and Keep-Away
// (scenarios/) are two values of it; tests build their own.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "agent/field/pose2.hpp"
#include "behaviors/player/player.hpp"
#include "ssl_gym/match/pass_judge.hpp"

namespace ssl::gym {

struct SoccerTask {
  std::string name;
  std::vector<agent::Pose2> learners;   // global frame (x toward the right-hand goal)
  std::vector<agent::Pose2> opponents;  // scripted, on the other team
  behaviors::Decider opponent_decider;  // what each opponent does (empty: stand)
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  double time_limit_s = 100.0;  // simulated; reaching it truncates (Decision 3)
  float pass_reward = 1.0F;
  PassRules pass_rules;  // envs.md 3.6's distances by default
  // Keep-Away: an opponent this close to the ball ends the episode with this reward.
  bool opponent_ends_episode = false;
  double opponent_reach_m = 0.5;
  float opponent_reward = -10.0F;

  int team_size() const { return static_cast<int>(learners.size()); }
};

}  // namespace ssl::gym
