#pragma once
// Who holds the ball and when a pass is complete, judged on ground truth (envs.md 3.6): the
// ball passes from the holder h to a teammate j when h is more than 2 m from it and j less
// than 1 m; the pass counts only if h kicked it (the ball left h fast while h was next to it)
// and it travelled more than 2 m from where h got it. Walking away from a still ball while a
// teammate walks up to it hands possession over without a pass, and so does a ball pushed
// along at walking pace. The original judged the distances alone; the kick condition is ours,
// so that two players cannot farm the reward by swapping places around a ball.
#include <Eigen/Core>

#include <span>

namespace ssl::gym {

struct PassRules {
  double lose_distance_m = 2.0;     // the holder is this far from the ball: it has let it go
  double receive_distance_m = 1.0;  // a teammate this close to the ball has it
  double travel_m = 2.0;            // the ball must go further than this from where h got it
  // A kick: the ball moving at least this fast while the holder is within kick_reach_m of it.
  // Walking (0.1-0.2 m/s) pushes the ball well below it; the shortest pass needs ~1 m/s.
  double kick_speed_m_s = 0.6;
  double kick_reach_m = 0.8;
};

// One ground-truth sample: the time, the ball and every teammate (by team index).
struct PassSample {
  double time_s = 0;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  std::span<const Eigen::Vector2d> players;
};

struct PassEvent {
  bool completed = false;    // a rewarded pass
  bool handed_over = false;  // possession changed (a pass or not)
  int from = -1;
  int to = -1;
};

class PassJudge {
 public:
  explicit PassJudge(PassRules rules = {}) : rules_(rules) {}

  // Forget the holder (a new episode).
  void reset();
  // Feeds the next sample; at most one possession change per sample.
  PassEvent observe(const PassSample& s);

  int holder() const { return holder_; }
  bool kicked() const { return kicked_; }
  int passes() const { return passes_; }

 private:
  PassRules rules_;
  int holder_ = -1;
  Eigen::Vector2d got_at_ = Eigen::Vector2d::Zero();
  bool kicked_ = false;
  bool has_previous_ = false;
  double previous_time_s_ = 0;
  Eigen::Vector2d previous_ball_ = Eigen::Vector2d::Zero();
  int passes_ = 0;
};

}  // namespace ssl::gym
