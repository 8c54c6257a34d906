#include "ssl_gym/match/pass_judge.hpp"

namespace ssl::gym {

void PassJudge::reset() {
  holder_ = -1;
  kicked_ = false;
  has_previous_ = false;
  passes_ = 0;
}

PassEvent PassJudge::observe(const PassSample& s) {
  PassEvent event;
  const int n = static_cast<int>(s.players.size());
  auto distance = [&](int i) { return (s.players[static_cast<std::size_t>(i)] - s.ball).norm(); };

  if (holder_ >= 0 && !kicked_ && has_previous_ && s.time_s > previous_time_s_) {
    const double speed = (s.ball - previous_ball_).norm() / (s.time_s - previous_time_s_);
    // The ball was next to the holder when it started moving fast: judged at the sample before,
    // since at 40 ms between samples a kicked ball is already a few centimetres away.
    const double reach = (s.players[static_cast<std::size_t>(holder_)] - previous_ball_).norm();
    if (speed >= rules_.kick_speed_m_s && reach <= rules_.kick_reach_m) kicked_ = true;
  }
  has_previous_ = true;
  previous_time_s_ = s.time_s;
  previous_ball_ = s.ball;

  // The closest teammate within reach of the ball, other than the holder.
  int receiver = -1;
  double best = rules_.receive_distance_m;
  for (int i = 0; i < n; ++i) {
    if (i == holder_) continue;
    const double d = distance(i);
    if (d < best) {
      best = d;
      receiver = i;
    }
  }
  if (receiver < 0) return event;
  if (holder_ < 0) {
    holder_ = receiver;
    got_at_ = s.ball;
    kicked_ = false;
    return event;
  }
  if (distance(holder_) <= rules_.lose_distance_m) return event;
  event.handed_over = true;
  event.from = holder_;
  event.to = receiver;
  event.completed = kicked_ && (s.ball - got_at_).norm() > rules_.travel_m;
  if (event.completed) ++passes_;
  holder_ = receiver;
  got_at_ = s.ball;
  kicked_ = false;
  return event;
}

}  // namespace ssl::gym
