#pragma once
// Torso tilt from GYR and ACC (protocol.md 5 and 13.6): a complementary filter on the direction
// of "up" seen in the torso frame. The gyro (deg/s in the torso frame, decoded to rad/s) turns
// that vector every cycle; the accelerometer, which reads the reaction to gravity (+9.81 on z
// when upright and still), pulls it back whenever its magnitude is close to g, i.e. whenever the
// torso is not being shaken or teleported (beam/init spikes of 29-46 m/s^2).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ssl::agent {

inline constexpr double kGravity = 9.81;

struct OrientationFilterParams {
  double accel_gain = 0.08;          // per cycle fraction of the gap to the ACC direction
  double accel_tolerance = 0.25;     // | |a| - g | / g above which ACC is not trusted
  double settle_cycles = 5;          // cycles of full trust after a reset (converges at once)
};

// Torso tilt: `up` is the world's +z in the torso frame. Roll and pitch follow the NAO frame:
// pitch > 0 leans the torso forward (+y down), roll > 0 leans it to the right (+x down).
struct TorsoTilt {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();

  double tilt_rad() const;   // angle between the torso's z axis and the vertical
  double pitch_rad() const;  // atan2(-up.y, up.z)
  double roll_rad() const;   // atan2(-up.x, up.z)
  // Rotation taking torso-frame vectors into a frame with the same heading and a vertical z
  // (the smallest rotation that maps `up` onto +z).
  Eigen::Matrix3d level_rotation() const;
};

class OrientationFilter {
 public:
  explicit OrientationFilter(OrientationFilterParams params = {}) : params_(params) {}

  // One cycle; either input may be missing. dt is the time since the previous update.
  void update(const Eigen::Vector3d* gyro_rad_s, const Eigen::Vector3d* accel_m_s2, double dt_s);
  void reset() { tilt_ = {}; cycles_since_reset_ = 0; }

  const TorsoTilt& tilt() const { return tilt_; }
  // Yaw rate about the world vertical, from the gyro and the current tilt (for odometry).
  double vertical_rate_rad_s() const { return vertical_rate_; }

 private:
  OrientationFilterParams params_;
  TorsoTilt tilt_;
  double vertical_rate_ = 0;
  int cycles_since_reset_ = 0;
};

}  // namespace ssl::agent
