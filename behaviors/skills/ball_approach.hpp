#pragma once
// The way to a kick's spot behind the ball: the geometry (round the ball when it is in the way,
// lined up behind it for the last stretch) and the steering along it. The walk turns on the
// spot several times faster than it may curve, steps sideways slowly and reverses a turn only
// after a second, so the steering walks forward toward each point, turns on the spot when far
// off, and keeps turning the same way past the half turn. Pure functions and a value state.
#include <Eigen/Core>

#include <optional>

#include "agent/field/pose2.hpp"
#include "behaviors/motion/skill_params.hpp"
#include "behaviors/motion/walk_engine.hpp"

namespace ssl::behaviors {

// Where to walk next on the way to `goal` near the ball: the goal itself when the straight way
// passes clear of the ball, else a point leading round the ball toward it.
Eigen::Vector2d round_the_ball(const Eigen::Vector2d& self, const Eigen::Vector2d& ball,
                               const Eigen::Vector2d& goal);

// Behind the kick spot near the kick line, roughly facing the kick's way (facing: unit vector
// of its heading): close enough for the last stretch on the ball as seen. `slack` > 1 widens
// every bound, for a robot already on it.
bool lined_up(const Eigen::Vector2d& self, const Eigen::Vector2d& facing, const Eigen::Vector2d& spot,
              double heading_error_rad, double slack);

struct SteerState {
  bool turning = false;  // turning on the spot until roughly facing the way
  bool settled = false;  // the walk came to rest before this turn on the spot began
  double turn_sign = 0;  // the way the last turn went
};

struct SteerLimits {
  WalkCommand max;            // the walk's top speeds (turn: on the spot)
  WalkCommand precise;        // the slow gait's
  double walking_turn_rad_s;  // the turn rate a walk stepping forward may ask for
  double speed_cap_m_s;       // forward, here: a fast walk needs half a metre to stop
  double turn_step_rad;       // the turn of one step on the spot
};

// How fast a robot `ball_distance_m` from the ball may walk toward it: slow enough near it to
// stop or turn without walking into it.
double near_ball_speed(double ball_distance_m, const WalkCommand& max);

// The command toward `goal`: facing the way there and walking forward, then, near it, to
// `final_heading` (when given) stepping into place; passing through (`final_heading` empty)
// keeps a walking speed. A turn on the spot starts from a walk at rest (`walk_at_rest`): turned
// out of a walk's steps, it comes out anywhere from a quarter of its rate to none at all.
WalkCommand steer_to(const agent::Pose2& self, const Eigen::Vector2d& goal,
                     std::optional<double> final_heading, const ApproachParams& p, const SteerLimits& limits,
                     bool walk_at_rest, SteerState& state);

}  // namespace ssl::behaviors
