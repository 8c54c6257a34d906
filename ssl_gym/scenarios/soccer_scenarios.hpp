#pragma once
// The soccer scenarios of envs.md 3.6 as SoccerTask values, and their registration under
// "soccer/passing" and "soccer/keepaway" with the parameters an experiment file may set.
//
// Both start as the original does: three learners at (0, -9), (-9, 9) and (9, 9), the ball at
// (0, -8.7), 100 s of game time. Each learner faces the ball. Keep-Away's taker starts at the
// centre spot (the original does not say where; ours is configurable), facing the ball.
#include "envs/api/env_registry.hpp"
#include "ssl_gym/match/soccer_task.hpp"

namespace ssl::gym {

// +1 per completed pass, no opponent.
SoccerTask passing_task();
// +1 per completed pass; -10 and the end when the taker is within 0.5 m of the ball.
SoccerTask keepaway_task(const Eigen::Vector2d& taker = Eigen::Vector2d::Zero());

// Parameters (all optional): server (0 the stand-in, 1 rcssserver3d: the executable named by
// SSL_RCSSSERVER3D, else "rcssserver3d" on the PATH), seed (the server's), noise (vision
// noise on the stand-in), time_limit_s, max_episode_steps, min_decision_cycles,
// max_decision_cycles, control, notify_moved, and for Keep-Away taker_x, taker_y.
void register_soccer_envs(envs::EnvRegistry& registry);

}  // namespace ssl::gym
