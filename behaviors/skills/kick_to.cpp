#include "behaviors/skills/kick_to.hpp"

#include <algorithm>
#include <cmath>

#include "behaviors/skills/walk_to.hpp"

namespace ssl::behaviors {

KickTo::KickTo(WalkEngine& engine, const SkillParams& params, bool dribble) : engine_(&engine), dribble_(dribble) {
  for (const auto& k : params.kicks) {
    KeyframeSequence m{k.name + "_left", {}};
    for (const auto& f : k.motion.frames) m.frames.push_back({f.duration_s, mirrored(f.pose)});
    left_motions_.push_back(std::move(m));
  }
}

void KickTo::start(const SkillContext& ctx, const agent::Decision& d) {
  (void)ctx;
  target_ = d.target.position;
  phase_ = Phase::kApproach;
  aligned_cycles_ = 0;
  aligning_ = false;
  steer_ = {};
  corner_.reset();
}

Status KickTo::approach(const SkillContext& ctx, SkillOutput& out) {
  const auto& w = ctx.world;
  const auto& p = ctx.params;
  const Eigen::Vector2d ball = w.ball.position;
  const Eigen::Vector2d to_target = target_ - ball;
  const double distance = to_target.norm();
  const Eigen::Vector2d dir = distance > 1e-6 ? Eigen::Vector2d(to_target / distance) : Eigen::Vector2d(1, 0);
  kick_ = 0;
  for (std::size_t i = 0; i < p.kicks.size(); ++i)
    if (&p.kicks[i] == &p.kick_for(distance)) kick_ = i;
  const KickParams& k = p.kicks[kick_];
  // The foot on the side the ball already lies on is the shorter way round.
  const Eigen::Vector2d rel_ball = w.self.pose.to_relative(ball);
  if (rel_ball.norm() > 0.5) left_foot_ = w.self.pose.to_relative(ball + dir).y() > rel_ball.y();
  const double side = left_foot_ ? k.ball_side_m : -k.ball_side_m;
  // The ball leaves the kick angle_rad toward the support foot's side: face that far the other
  // way, so that it goes to the target.
  const double heading = std::atan2(dir.y(), dir.x()) + (left_foot_ ? k.angle_rad : -k.angle_rad);
  const Eigen::Vector2d facing(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d normal(-facing.y(), facing.x());
  const Eigen::Vector2d spot = ball - facing * k.ball_forward_m - normal * side;
  const double heading_error = agent::wrap_angle(heading - w.self.pose.heading_rad);
  const auto max = engine_->max_speed();
  WalkCommand c;
  if (dribble_) {
    // Walk through the ball: aim at a point past it on the line to the target (no kick, so
    // no kick angle to aim off by).
    c = WalkTo::command_to(w.self.pose, {ball + dir * 0.3, std::atan2(dir.y(), dir.x())}, p, max, false, nullptr);
    out.targets = engine_->step(c, ctx.dt_s, w.self.tilt);
    out.walking = true;
    return (ball - target_).norm() < 0.3 ? Status::kDone : Status::kRunning;
  }
  // Lined up behind the ball (with some slack once there, so that the sway does not send the
  // robot back out): the last stretch on the ball as seen; else walk to a point behind the
  // spot, round the ball if it is in the way, and turn to the kick's heading there.
  aligning_ = lined_up(w.self.pose.position, facing, spot, heading_error, aligning_ ? 1.5 : 1.0);
  if (!aligning_) {
    const Eigen::Vector2d staging = spot - facing * kStagingM;
    const Eigen::Vector2d self = w.self.pose.position;
    // Near the point behind the spot: turn to the kick's heading there. Else toward it, round
    // the ball if it is in the way, and round other robots.
    Eigen::Vector2d via = staging;
    const Eigen::Vector2d around = round_the_ball(self, ball, staging);
    if ((staging - self).norm() >= 0.25 && around != staging) {
      // Round the ball by corners, each held until reached: a point that moves as the robot
      // walks keeps asking for a new turn, and every turn on the spot costs its stop first.
      if (!corner_ || (ball + *corner_ - self).norm() < 0.15) corner_ = around - ball;
      via = ball + *corner_;
    } else {
      corner_.reset();
    }
    if (via == staging) via = WalkTo::waypoint(w, {staging, heading}).position;
    const SteerLimits limits{max, engine_->precise_speed(), engine_->walking_turn_rad_s(),
                             near_ball_speed((ball - self).norm(), max), engine_->params().turn_in_place_rad};
    c = steer_to(w.self.pose, via, via == staging ? std::optional<double>(heading) : std::nullopt, p.approach,
                 limits, engine_->at_rest(), steer_);
    aligned_cycles_ = 0;
    ++phase_cycles_.walk;
    if (steer_.turning) ++phase_cycles_.turn;
  } else {
    ++phase_cycles_.align;
    // Close: align on the ball as seen, which is more precise than the self-localized pose,
    // and, sideways and in heading, as it will lie once a stop called now is walked out: the
    // side steps still open carry the body on by up to a step's width, and it is there that
    // the placement is judged. Forward, the stop's steps fall short of their plan, and the
    // ball as seen now is the better guess (docs/results/skills.md).
    const Eigen::Vector2d want(k.ball_forward_m, side);
    const agent::Pose2 rest = engine_->rest_shift();
    const Eigen::Vector2d err(w.ball.relative.x() - want.x(),
                              rest.to_relative(w.ball.relative).y() - want.y());
    const double rest_heading_error = agent::wrap_angle(heading_error - rest.heading_rad);
    const auto precise = engine_->precise_speed();
    // Straight on and well off: a few steps of the faster gait; the last centimetres in the
    // slow one, which places the feet precisely. Far behind, "straight on" allows more of a
    // sideways and heading error, which the steps in correct as they go (in the slow gait
    // alone, the last half metre took up to 7 s).
    const double far = std::max(0.0, err.x() - 0.1);
    const bool straight =
        std::abs(err.y()) < 0.04 + 0.25 * far && std::abs(rest_heading_error) < 0.15 + 0.3 * far;
    const double ahead = straight && err.x() > 0.1 ? kLastStretchSpeed : precise.forward_m_s * 0.6;
    c.forward_m_s = std::clamp(1.5 * err.x(), -precise.forward_m_s * 0.5, ahead);
    c.left_m_s = std::clamp(2.0 * err.y(), -precise.left_m_s, precise.left_m_s);
    c.turn_rad_s =
        std::clamp(1.0 * rest_heading_error, -engine_->walking_turn_rad_s(), engine_->walking_turn_rad_s());
    // The sway moves the ball sideways in view by a few centimetres: stop when roughly in
    // place and judge the placement standing still. Aligning to a tighter tolerance than the
    // judgement's keeps a robot at the edge of it from stopping, being refused and stopping
    // again without ever stepping.
    // A ball too far ahead stays so through the stop, and the kicks mis-hit it sooner than one
    // too close (type 3's short kick at 1 cm further than its placement).
    const bool near = err.norm() < 0.8 * p.approach.kick_tolerance_m && err.x() < kFurthestAheadM &&
                      std::abs(rest_heading_error) < 0.1;
    aligned_cycles_ = near ? aligned_cycles_ + 1 : 0;
    if (aligned_cycles_ >= 3) {
      phase_ = Phase::kStop;
      settled_sum_.setZero();
      settled_cycles_ = 0;
      rest_cycles_ = 0;
    }
  }
  out.targets = engine_->step(c, ctx.dt_s, w.self.tilt);
  out.walking = true;
  return Status::kRunning;
}

void KickTo::hold_head(const SkillParams& params, JointTargets& targets) {
  targets[JointId::kNeckYaw] = 0.0;
  targets[JointId::kNeckPitch] = params.head.pitch_rad;
}

Status KickTo::step(const SkillContext& ctx, SkillOutput& out) {
  const Status s = step_phase(ctx, out);
  if (phase_ != Phase::kApproach) {
    hold_head(ctx.params, out.targets);
    out.owns_head = true;
  }
  return s;
}

Status KickTo::step_phase(const SkillContext& ctx, SkillOutput& out) {
  switch (phase_) {
    case Phase::kApproach:
      return approach(ctx, out);
    case Phase::kStop: {
      ++phase_cycles_.stop;
      out.targets = engine_->step(WalkCommand{}, ctx.dt_s, ctx.world.self.tilt);
      out.walking = true;
      if (!engine_->at_rest()) return Status::kRunning;
      // The kicks are tuned from a robot that has stood still for a while: the sway of the last
      // steps dies out first, and the ball is judged after it, with the head still.
      if (++rest_cycles_ <= kRestCycles) return Status::kRunning;
      if (ctx.world.ball.seen_this_cycle) {
        settled_sum_ += ctx.world.ball.relative;
        ++settled_cycles_;
      }
      if (settled_cycles_ < 5) {
        // A ball not seen standing here (out of view, or gone) is looked for walking again.
        if (rest_cycles_ > kRestCycles + kLookCycles) {
          phase_ = Phase::kApproach;
          aligned_cycles_ = 0;
        }
        return Status::kRunning;
      }
      const auto& k = ctx.params.kicks[kick_];
      const Eigen::Vector2d want(k.ball_forward_m, left_foot_ ? k.ball_side_m : -k.ball_side_m);
      // A kick's own tolerance tightens the judgement only: the alignment still stops at the
      // approach's bound, since aligning tighter does not leave the ball closer (the error is
      // made in the stop; docs/results/skills.md), it only takes longer.
      const double tolerance =
          k.placement_tolerance_m > 0 ? k.placement_tolerance_m : ctx.params.approach.kick_tolerance_m;
      const bool placed = (settled_sum_ / settled_cycles_ - want).norm() < tolerance;
      if (!placed) {
        ++placements_refused_;
        phase_ = Phase::kApproach;
        aligned_cycles_ = 0;
        return Status::kRunning;
      }
      if (k.foot_frames.empty()) {
        const auto& motion = left_foot_ ? left_motions_[kick_] : k.motion;
        player_.start(motion, ctx.world.self.joints);
      }
      kick_elapsed_s_ = 0;
      ++kicks_started_;
      phase_ = Phase::kKick;
      return Status::kRunning;
    }
    case Phase::kKick: {
      ++phase_cycles_.kick;
      out.control = ctx.params.kicks[kick_].control;
      const auto& frames = ctx.params.kicks[kick_].foot_frames;
      bool done = false;
      if (frames.empty()) {
        out.targets = player_.step(ctx.dt_s);
        done = player_.done();
      } else {
        kick_elapsed_s_ += ctx.dt_s;
        out.targets = engine_->foot_pose(foot_kick_pose(frames, kick_elapsed_s_, left_foot_ ? Leg::kLeft : Leg::kRight),
                                         ctx.world.self.tilt);
        done = kick_elapsed_s_ >= total_s(frames);
      }
      if (done) {
        engine_->reset();
        phase_ = Phase::kDone;
      }
      return Status::kRunning;
    }
    case Phase::kDone:
      out.targets = engine_->stand_pose(ctx.world.self.tilt);
      return Status::kDone;
  }
  return Status::kDone;
}

}  // namespace ssl::behaviors
