#pragma once
// ODE's vectors and rotation matrices as Eigen values.
#include <ode/ode.h>
#include <Eigen/Core>

namespace ssl::standin {

inline Eigen::Vector3d to_eigen(const dReal* v) { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d rotation_of(dBodyID b) {
  const dReal* r = dBodyGetRotation(b);  // row-major 3x4
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

}  // namespace ssl::standin
