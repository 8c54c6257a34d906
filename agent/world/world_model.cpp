#include "agent/world/world_model.hpp"

#include <algorithm>
#include <cmath>

#include "agent/field/field_geometry.hpp"

namespace ssl::agent {

namespace {

constexpr double kCycle_s = 0.02;  // protocol.md 4
// Teammates' ball reports are used only once our own sighting is older than this.
constexpr double kTrustOwnBall_s = 1.0;
constexpr double kHeardBallSigma_m = 0.5;

}  // namespace

WorldModel::WorldModel(const server_bridge::RobotModel& model, std::string team_name, WorldModelParams params)
    : params_(params),
      team_name_(std::move(team_name)),
      kinematics_(model),
      orientation_(params.orientation),
      leg_odometry_(params.leg_odometry),
      localizer_(params.localization),
      ball_(params.ball, params.roll),
      players_(params.players) {}

void WorldModel::notify_beam(const Pose2& target) {
  localizer_.reset_to(target, params_.beam_xy_sigma_m, params_.beam_heading_sigma_rad);
  publish_pose();
}

void WorldModel::publish_pose() {
  const auto& est = localizer_.estimate();
  state_.self.pose = est.pose;
  state_.self.position_sigma_m = est.position_sigma_m;
  state_.self.heading_sigma_rad = est.heading_sigma_rad;
  state_.self.localized = est.valid;
  state_.self.localization_quality = est.quality;
}

const WorldState& WorldModel::update(const server_bridge::Percept& p,
                                     const std::optional<Eigen::Vector2d>& walk_translation_m) {
  ++state_.cycle;
  game_.update(p);
  state_.game = game_.info();
  double dt = kCycle_s;
  if (p.time_s) {
    if (last_server_time_s_ >= 0) dt = std::clamp(*p.time_s - last_server_time_s_, 0.0, 10 * kCycle_s);
    last_server_time_s_ = *p.time_s;
  }
  const Eigen::Vector2d legs = update_body(p, dt);
  localizer_.predict({walk_translation_m.value_or(legs), orientation_.vertical_rate_rad_s() * dt});
  const server_bridge::VisionPercept* vision = p.vision ? &*p.vision : nullptr;
  state_.vision_this_cycle = vision != nullptr;
  if (vision) update_vision(*vision);
  publish_pose();
  update_ball(vision, dt);
  update_hearing(p);
  state_.teammates = players_.teammates();
  state_.opponents = players_.opponents();
  if (state_.game.unum >= 1 && state_.game.unum <= kTeamSize) {
    auto& me = state_.teammates[static_cast<std::size_t>(state_.game.unum - 1)];
    me.position = state_.self.pose.position;
    me.last_update_s = state_.game.game_time_s;
    me.seen = true;
    me.fallen = is_fallen(state_.self.fall);
  }
  return state_;
}

Eigen::Vector2d WorldModel::update_body(const server_bridge::Percept& p, double dt) {
  SelfState& s = state_.self;
  s.joints = joint_angles_from(p.joint_angle_rad, s.joints);
  kinematics_.compute(s.joints, poses_);
  s.camera_in_torso = poses_[kinematics_.camera_body()];
  orientation_.update(p.gyro_rad_s ? &*p.gyro_rad_s : nullptr, p.accel_m_s2 ? &*p.accel_m_s2 : nullptr, dt);
  s.tilt = orientation_.tilt();
  s.fall = classify_fall(s.tilt, params_.falls);
  // The torso stands as high above the ground as its lowest sole lies below it, levelled.
  const Eigen::Matrix3d level = s.tilt.level_rotation();
  const auto& model = kinematics_.model();
  double lowest = 0;
  for (int body : {kinematics_.left_foot_body(), kinematics_.right_foot_body(), kinematics_.left_toe_body(),
                   kinematics_.right_toe_body()}) {
    if (body >= 0) lowest = std::min(lowest, (level * sole_centre(model, poses_, body)).z());
  }
  s.torso_height_m = -lowest;
  for (std::size_t f = 0; f < server_bridge::kFootCount; ++f) s.foot_contact[f] = p.force[f].has_value();
  return leg_odometry_.update(kinematics_, poses_, level, p.force);
}

void WorldModel::update_vision(const server_bridge::VisionPercept& v) {
  const ViewGeometry view{state_.self.camera_in_torso, state_.self.tilt.level_rotation()};
  collect_field_sightings(v, view, state_.game.side, sightings_);
  localizer_.correct(sightings_);
  const auto& est = localizer_.estimate();
  if (est.valid) {
    players_.observe(v, view, est.pose, state_.self.torso_height_m, team_name_, state_.game.unum,
                     state_.game.game_time_s);
  }
}

void WorldModel::update_ball(const server_bridge::VisionPercept* v, double dt) {
  BallState& b = state_.ball;
  ball_.predict(dt);
  b.seen_this_cycle = false;
  if (v && v->ball && state_.self.localized) {
    const ViewGeometry view{state_.self.camera_in_torso, state_.self.tilt.level_rotation()};
    const Eigen::Vector2d rel = view.egocentric(*v->ball).head<2>();
    const double sigma = params_.ball_sigma_base_m + params_.ball_sigma_per_m * rel.norm() +
                         state_.self.position_sigma_m.norm();
    ball_.observe(state_.self.pose.to_field(rel), sigma, state_.game.game_time_s);
    b.seen_this_cycle = true;
    b.last_seen_s = state_.game.game_time_s;
  }
  const auto& e = ball_.estimate();
  b.known = e.valid;
  b.position = e.position;
  b.velocity = e.velocity;
  b.rest_position = ball_.rest_position();
  b.position_sigma_m = e.covariance.diagonal().head<2>().cwiseSqrt();
  b.relative = state_.self.pose.to_relative(e.position);
}

void WorldModel::update_hearing(const server_bridge::Percept& p) {
  state_.heard_this_cycle.clear();
  for (const auto& h : p.heard) {
    // The label is the speaker's team (protocol.md 7); our own words come back as "self".
    if (h.self || h.team != team_name_) continue;
    auto m = decode_team_message(h.text, params_.comm, h.game_time_s);
    if (!m || m->unum == state_.game.unum) continue;
    players_.hear(*m);
    auto& comm = state_.teammate_comm[static_cast<std::size_t>(m->unum - 1)];
    if (m->time_s >= comm.time_s) comm = {m->comm, m->time_s};
    const bool own_ball_stale =
        state_.ball.last_seen_s < 0 || state_.game.game_time_s - state_.ball.last_seen_s > kTrustOwnBall_s;
    if (m->ball && own_ball_stale) {
      ball_.observe(*m->ball, kHeardBallSigma_m, m->time_s);
      state_.ball.known = true;
      state_.ball.position = ball_.estimate().position;
      state_.ball.velocity = ball_.estimate().velocity;
      state_.ball.rest_position = ball_.rest_position();
      state_.ball.relative = state_.self.pose.to_relative(state_.ball.position);
    }
    state_.heard_this_cycle.push_back(std::move(*m));
  }
}

}  // namespace ssl::agent
