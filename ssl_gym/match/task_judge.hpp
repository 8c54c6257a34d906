#pragma once
// A SoccerTask's rewards and ends, cycle by cycle, on ground truth: passes (pass_judge), the
// opponent at the ball, and the ball leaving the field. A ball out ends the episode with no
// reward: there is no referee in a training match to bring it back, and kicking it out must
// not be a way to stop an episode that is going badly, nor to farm anything.
#include "ssl_gym/match/field_truth.hpp"
#include "ssl_gym/match/pass_judge.hpp"
#include "ssl_gym/match/soccer_task.hpp"

namespace ssl::gym {

enum class TaskEnd { kNone, kOpponentAtBall, kBallOut };

struct CycleOutcome {
  float reward = 0;
  int passes = 0;
  TaskEnd end = TaskEnd::kNone;
};

class TaskJudge {
 public:
  explicit TaskJudge(const SoccerTask& task) : task_(&task), passes_(task.pass_rules) {}
  void reset() { passes_.reset(); }
  // `truth` lists the learners first, then the opponents (the match's robot order).
  CycleOutcome judge(double time_s, const FieldTruth& truth);
  const PassJudge& passes() const { return passes_; }

 private:
  const SoccerTask* task_;
  PassJudge passes_;
  std::vector<Eigen::Vector2d> learners_;
};

}  // namespace ssl::gym
