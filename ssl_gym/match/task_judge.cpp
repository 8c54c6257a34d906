#include "ssl_gym/match/task_judge.hpp"

namespace ssl::gym {

CycleOutcome TaskJudge::judge(double time_s, const FieldTruth& truth) {
  CycleOutcome out;
  if (!truth.complete()) return out;
  const Eigen::Vector2d ball = *truth.ball;
  const int n = task_->team_size();
  learners_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) learners_[static_cast<std::size_t>(i)] = *truth.robots[static_cast<std::size_t>(i)];
  const PassEvent e = passes_.observe({time_s, ball, learners_});
  if (e.completed) {
    out.passes = 1;
    out.reward += task_->pass_reward;
  }
  if (task_->opponent_ends_episode) {
    for (std::size_t k = static_cast<std::size_t>(n); k < truth.robots.size(); ++k) {
      if ((*truth.robots[k] - ball).norm() < task_->opponent_reach_m) {
        out.reward += task_->opponent_reward;
        out.end = TaskEnd::kOpponentAtBall;
        return out;
      }
    }
  }
  if (ball_out_of_field(ball)) out.end = TaskEnd::kBallOut;
  return out;
}

}  // namespace ssl::gym
