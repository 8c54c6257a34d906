#include "agent/localization/self_localizer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agent/field/field_geometry.hpp"
#include "agent/localization/landmark_pose.hpp"

namespace ssl::agent {

namespace {

// A Gaussian log-likelihood cut off at the outlier floor: one bad sighting cannot wipe out a
// particle, and no exp/log is needed per sighting and particle.
double truncated_log(double z2, double max_penalty) { return -std::min(0.5 * z2, max_penalty); }

}  // namespace

SelfLocalizer::SelfLocalizer(SelfLocalizerParams params) : params_(params), rng_(params.seed) {
  particles_.resize(static_cast<std::size_t>(params_.particles));
  reset_uniform();
  estimate_.valid = false;
  estimate_.resets = 0;
}

void SelfLocalizer::reset_uniform() {
  std::uniform_real_distribution<double> ux(-kFieldLength / 2, kFieldLength / 2);
  std::uniform_real_distribution<double> uy(-kFieldWidth / 2, kFieldWidth / 2);
  std::uniform_real_distribution<double> ut(-std::numbers::pi, std::numbers::pi);
  for (auto& p : particles_) p = {{{ux(rng_), uy(rng_)}, ut(rng_)}, 1.0 / particles_.size()};
  update_estimate();
}

void SelfLocalizer::reset_to(const Pose2& pose, double xy_sigma_m, double heading_sigma_rad) {
  std::normal_distribution<double> nxy(0, xy_sigma_m);
  std::normal_distribution<double> nt(0, heading_sigma_rad);
  for (auto& p : particles_) {
    p.pose = {pose.position + Eigen::Vector2d(nxy(rng_), nxy(rng_)), wrap_angle(pose.heading_rad + nt(rng_))};
    p.weight = 1.0 / particles_.size();
  }
  estimate_.valid = true;
  ++estimate_.resets;
  low_quality_frames_ = 0;
  update_estimate();
}

void SelfLocalizer::predict(const Pose2& d) {
  const double dist = d.position.norm();
  std::normal_distribution<double> nxy(0, params_.odo_xy_sigma_m + params_.odo_xy_fraction * dist);
  std::normal_distribution<double> nt(0, params_.odo_heading_sigma_rad + params_.odo_heading_fraction * std::abs(d.heading_rad));
  for (auto& p : particles_) {
    const Pose2 noisy{d.position + Eigen::Vector2d(nxy(rng_), nxy(rng_)), d.heading_rad + nt(rng_)};
    p.pose = p.pose.moved(noisy);
  }
  update_estimate();
}

SelfLocalizer::LogLikelihood SelfLocalizer::log_likelihood(const Pose2& pose, const FieldSightings& s) const {
  const double max_penalty = -std::log(params_.outlier_floor);
  const double c = std::cos(pose.heading_rad), sn = std::sin(pose.heading_rad);
  LogLikelihood ll;
  for (const auto& l : s.landmarks) {
    // Expected relative position, then the error split into range and bearing (the bearing
    // error is the cross product over both ranges: exact for small errors, no atan2).
    const Eigen::Vector2d d = l.field - pose.position;
    const Eigen::Vector2d expected(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y());
    const double range = expected.norm();
    const double seen = l.relative.norm();
    const double er = seen - range;
    const double eb = (expected.x() * l.relative.y() - expected.y() * l.relative.x()) / std::max(range * seen, 1e-6);
    const double sr = params_.landmark_range_sigma_m + params_.landmark_range_sigma_per_m * range;
    const double sb = params_.landmark_bearing_sigma_rad;
    ll.landmarks += truncated_log(er * er / (sr * sr) + eb * eb / (sb * sb), max_penalty);
  }
  const std::size_t n = std::min<std::size_t>(s.line_points.size(), static_cast<std::size_t>(params_.max_line_points));
  const std::size_t stride = n == 0 ? 1 : std::max<std::size_t>(1, s.line_points.size() / n);
  for (std::size_t i = 0, used = 0; i < s.line_points.size() && used < n; i += stride, ++used) {
    const Eigen::Vector2d& r = s.line_points[i];
    const Eigen::Vector2d f = pose.position + Eigen::Vector2d(c * r.x() - sn * r.y(), sn * r.x() + c * r.y());
    const double e = distance_to_nearest_line(f);
    const double sl = params_.line_sigma_m + params_.line_sigma_per_m * r.norm();
    ll.lines += truncated_log(e * e / (sl * sl), max_penalty);
  }
  return ll;
}

void SelfLocalizer::correct(const FieldSightings& s) {
  if (s.empty()) return;
  const auto landmark_pose = pose_from_landmarks(s.landmarks);
  if (!estimate_.valid) {
    if (!landmark_pose) return;  // lines alone cannot tell the halves apart: wait for landmarks
    reset_to(*landmark_pose, params_.reset_xy_sigma_m, params_.reset_heading_sigma_rad);
  }
  Quality quality = weigh(s);
  // The landmarks are judged on their own as well: lines fit the point-mirrored pose as well
  // as the true one, and where they outnumber the landmarks their fit hides a kidnap to the
  // other half that only the landmarks' names reveal.
  const bool misfit =
      quality.all < params_.kidnap_quality || (landmark_pose && quality.landmarks < params_.kidnap_quality);
  low_quality_frames_ = misfit ? low_quality_frames_ + 1 : 0;
  if (low_quality_frames_ >= params_.kidnap_frames && landmark_pose) {
    reset_to(*landmark_pose, params_.reset_xy_sigma_m, params_.reset_heading_sigma_rad);
    quality = weigh(s);
  }
  estimate_.quality = quality.all;
  double sum_sq = 0;
  for (const auto& p : particles_) sum_sq += p.weight * p.weight;
  if (1.0 / sum_sq < 0.5 * static_cast<double>(particles_.size())) resample();
  update_estimate();
}

SelfLocalizer::Quality SelfLocalizer::weigh(const FieldSightings& s) {
  const double n_landmarks = static_cast<double>(s.landmarks.size());
  const double n_obs =
      n_landmarks + static_cast<double>(std::min<std::size_t>(
                        s.line_points.size(), static_cast<std::size_t>(params_.max_line_points)));
  log_w_.resize(particles_.size());
  log_landmarks_.resize(particles_.size());
  double max_log = -1e300;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const LogLikelihood ll = log_likelihood(particles_[i].pose, s);
    log_w_[i] = ll.landmarks + ll.lines;
    log_landmarks_[i] = ll.landmarks;
    max_log = std::max(max_log, log_w_[i]);
  }
  // Quality: the weighted mean over particles of the geometric-mean likelihood per sighting,
  // close to 1 when the particles fit (measured 0.97 on the golden See messages), near the
  // outlier floor after a kidnap; the same over the landmarks alone (1 when none is seen).
  Quality q{0, n_landmarks > 0 ? 0.0 : 1.0};
  double total = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    q.all += particles_[i].weight * std::exp(log_w_[i] / n_obs);
    if (n_landmarks > 0) q.landmarks += particles_[i].weight * std::exp(log_landmarks_[i] / n_landmarks);
    particles_[i].weight *= std::exp(log_w_[i] - max_log);
    total += particles_[i].weight;
  }
  for (auto& p : particles_) p.weight /= total;
  return q;
}

void SelfLocalizer::resample() {
  // Low-variance (systematic) resampling, with a little jitter so identical copies spread.
  scratch_.clear();
  const double n = static_cast<double>(particles_.size());
  std::uniform_real_distribution<double> u(0, 1 / n);
  std::normal_distribution<double> jxy(0, 0.01);
  std::normal_distribution<double> jt(0, 0.004);
  double r = u(rng_), c = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t m = 0; m < particles_.size(); ++m) {
    const double target = r + static_cast<double>(m) / n;
    while (target > c && i + 1 < particles_.size()) c += particles_[++i].weight;
    Particle p = particles_[i];
    p.pose.position += Eigen::Vector2d(jxy(rng_), jxy(rng_));
    p.pose.heading_rad = wrap_angle(p.pose.heading_rad + jt(rng_));
    p.weight = 1 / n;
    scratch_.push_back(p);
  }
  particles_.swap(scratch_);
}

void SelfLocalizer::update_estimate() {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double sx = 0, sy = 0, total = 0;
  for (const auto& p : particles_) {
    mean += p.weight * p.pose.position;
    sx += p.weight * std::cos(p.pose.heading_rad);
    sy += p.weight * std::sin(p.pose.heading_rad);
    total += p.weight;
  }
  mean /= total;
  const double heading = std::atan2(sy, sx);
  Eigen::Vector2d var = Eigen::Vector2d::Zero();
  double var_t = 0;
  for (const auto& p : particles_) {
    const Eigen::Vector2d d = p.pose.position - mean;
    var += p.weight * d.cwiseProduct(d);
    const double dt = wrap_angle(p.pose.heading_rad - heading);
    var_t += p.weight * dt * dt;
  }
  estimate_.pose = {mean, heading};
  estimate_.position_sigma_m = (var / total).cwiseSqrt();
  estimate_.heading_sigma_rad = std::sqrt(var_t / total);
}

}  // namespace ssl::agent
