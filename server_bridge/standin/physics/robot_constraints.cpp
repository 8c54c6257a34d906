#include "server_bridge/standin/physics/robot_constraints.hpp"

#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <numbers>

#include "server_bridge/standin/physics/ode_eigen.hpp"

namespace ssl::standin {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vector6d row(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  Vector6d v;
  v << linear, angular;
  return v;
}

}  // namespace

void plane_space(const Eigen::Vector3d& n, Eigen::Vector3d& p, Eigen::Vector3d& q) {
  if (std::abs(n.z()) > std::sqrt(0.5)) {
    const double a = n.y() * n.y() + n.z() * n.z();
    const double k = 1 / std::sqrt(a);
    p = {0, -n.z() * k, n.y() * k};
    q = {a * k, -n.x() * p.z(), n.x() * p.y()};
  } else {
    const double a = n.x() * n.x() + n.y() * n.y();
    const double k = 1 / std::sqrt(a);
    p = {-n.y() * k, n.x() * k, 0};
    q = {-n.z() * p.y(), n.z() * p.x(), a * k};
  }
}

Eigen::Vector3d gyroscopic_torque(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& w, double h) {
  const Eigen::Vector3d l = inertia * w;
  Eigen::Matrix3d cross;
  cross << 0, -l.z(), l.y(), l.z(), 0, -l.x(), -l.y(), l.x(), 0;
  const Eigen::Matrix3d implicit = inertia - h * cross;
  if (implicit.determinant() == 0) return Eigen::Vector3d::Zero();
  return (inertia * implicit.inverse() - Eigen::Matrix3d::Identity()) * (l / h);
}

bool build_robot_problem(const RobotBody& robot, const std::vector<StaticContact>& contacts,
                         const WorldConstants& world, double h, RobotProblem& out) {
  constexpr int kSupported =
      dContactBounce | dContactSoftERP | dContactSoftCFM | dContactSlip1 | dContactSlip2;
  for (const auto& sc : contacts) {
    if ((sc.contact.surface.mode & ~kSupported) != 0 || sc.contact.surface.mu != dInfinity) return false;
  }
  const std::size_t nb = robot.bodies.size();
  out.bodies.resize(nb);
  out.stop_torque.assign(nb, Eigen::Vector3d::Zero());
  auto& rotation = out.rotation;
  auto& position = out.position;
  rotation.resize(nb);
  position.resize(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const dBodyID b = robot.bodies[i];
    dMass m;
    dBodyGetMass(b, &m);
    Eigen::Matrix3d body_inertia;
    body_inertia << m.I[0], m.I[1], m.I[2], m.I[4], m.I[5], m.I[6], m.I[8], m.I[9], m.I[10];
    rotation[i] = rotation_of(b);
    position[i] = to_eigen(dBodyGetPosition(b));
    SolverBody& s = out.bodies[i];
    s.mass_kg = m.mass;
    s.inertia = rotation[i] * body_inertia * rotation[i].transpose();
    const Eigen::Vector3d w = to_eigen(dBodyGetAngularVel(b));
    s.velocity << to_eigen(dBodyGetLinearVel(b)), w;
    s.force << to_eigen(dBodyGetForce(b)) + m.mass * world.gravity,
        to_eigen(dBodyGetTorque(b)) +
            (dBodyGetGyroscopicMode(b) ? gyroscopic_torque(s.inertia, w, h) : Eigen::Vector3d::Zero());
  }
  const double k = world.erp / h;
  out.groups.clear();
  out.rows.clear();
  for (std::size_t ji = 0; ji < robot.joints.size(); ++ji) {
    const dJointID id = robot.joints[ji];
    if (!id) continue;
    const HingeFrames& f = robot.hinge_frames[ji];
    const auto c1 = static_cast<std::size_t>(f.child), c2 = static_cast<std::size_t>(f.parent);
    ConstraintGroup group{f.child, f.parent, static_cast<int>(out.rows.size()), 5};
    const Eigen::Vector3d a1 = rotation[c1] * f.anchor_child, a2 = rotation[c2] * f.anchor_parent;
    const Eigen::Vector3d error = (a2 + position[c2]) - a1 - position[c1];
    for (int r = 0; r < 3; ++r) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(r);
      ConstraintRow ball;
      ball.j1 = row(e, a1.cross(e));
      ball.j2 = row(-e, e.cross(a2));
      ball.c = k * error(r);
      ball.cfm = world.cfm;
      out.rows.push_back(ball);
    }
    const Eigen::Vector3d ax1 = rotation[c1] * f.axis_child, ax2 = rotation[c2] * f.axis_parent;
    Eigen::Vector3d p, q;
    plane_space(ax1, p, q);
    const Eigen::Vector3d misalignment = ax1.cross(ax2);
    for (const Eigen::Vector3d& axis : {p, q}) {
      ConstraintRow align;
      align.j1 = row(Eigen::Vector3d::Zero(), axis);
      align.j2 = row(Eigen::Vector3d::Zero(), -axis);
      align.c = k * misalignment.dot(axis);
      align.cfm = world.cfm;
      out.rows.push_back(align);
    }

    // The sixth row: the motor, or the stop it has reached (dxJointLimitMotor).
    const double fmax = dJointGetHingeParam(id, dParamFMax);
    const double lo = dJointGetHingeParam(id, dParamLoStop), hi = dJointGetHingeParam(id, dParamHiStop);
    const double vel = dJointGetHingeParam(id, dParamVel);
    int limit = 0;
    double limit_error = 0;
    if ((lo >= -std::numbers::pi || hi <= std::numbers::pi) && lo <= hi) {
      const double angle = dJointGetHingeAngle(id);
      if (angle <= lo) {
        limit = 1;
        limit_error = angle - lo;
      } else if (angle >= hi) {
        limit = 2;
        limit_error = angle - hi;
      }
    }
    const bool powered = fmax > 0 && !(limit != 0 && lo == hi);
    if (powered || limit != 0) {
      ConstraintRow m;
      m.j1 = row(Eigen::Vector3d::Zero(), ax1);
      m.j2 = row(Eigen::Vector3d::Zero(), -ax1);
      if (limit == 0) {
        m.c = vel;
        m.cfm = dJointGetHingeParam(id, dParamCFM);
        m.lo = -fmax;
        m.hi = fmax;
      } else {
        if (powered) {
          double fm = fmax;
          if (vel > 0 || (vel == 0 && limit == 2)) fm = -fm;
          if ((limit == 1 && vel > 0) || (limit == 2 && vel < 0))
            fm *= dJointGetHingeParam(id, dParamFudgeFactor);
          out.stop_torque[c2] += fm * ax1;
          out.stop_torque[c1] -= fm * ax1;
        }
        m.c = -dJointGetHingeParam(id, dParamStopERP) / h * limit_error;
        m.cfm = dJointGetHingeParam(id, dParamStopCFM);
        if (lo == hi) {
          m.lo = -kInf;
          m.hi = kInf;
        } else {
          m.lo = limit == 1 ? 0 : -kInf;
          m.hi = limit == 1 ? kInf : 0;
          const double bounce = dJointGetHingeParam(id, dParamBounce);
          if (bounce > 0) {
            const double jv =
                ax1.dot(out.bodies[c1].velocity.tail<3>()) - ax1.dot(out.bodies[c2].velocity.tail<3>());
            if (limit == 1 && jv < 0) m.c = std::max(m.c, -bounce * jv);
            if (limit == 2 && jv > 0) m.c = std::min(m.c, -bounce * jv);
          }
        }
      }
      out.rows.push_back(m);
      group.rows = 6;
    }
    out.groups.push_back(group);
  }
  for (std::size_t i = 0; i < nb; ++i) out.bodies[i].force.tail<3>() += out.stop_torque[i];

  out.first_contact_row = static_cast<int>(out.rows.size());
  for (const auto& sc : contacts) {
    const dContact& c = sc.contact;
    const auto b = static_cast<std::size_t>(sc.body);
    const Eigen::Vector3d n(c.geom.normal[0], c.geom.normal[1], c.geom.normal[2]);
    const Eigen::Vector3d arm = Eigen::Vector3d(c.geom.pos[0], c.geom.pos[1], c.geom.pos[2]) - position[b];
    const int mode = c.surface.mode;
    out.groups.push_back({sc.body, -1, static_cast<int>(out.rows.size()), 3});
    ConstraintRow normal;
    normal.j1 = row(n, arm.cross(n));
    normal.lo = 0;
    const double erp = (mode & dContactSoftERP) ? c.surface.soft_erp : world.erp;
    const double depth = std::max(c.geom.depth - world.surface_layer_m, 0.0);
    normal.c = erp / h * depth;
    if ((mode & dContactBounce) && c.surface.bounce_vel >= 0) {
      const double outgoing = normal.j1.dot(out.bodies[b].velocity);
      const double incoming = -outgoing;
      if (incoming > c.surface.bounce_vel) normal.c = std::max(normal.c, c.surface.bounce * incoming);
    }
    normal.cfm = (mode & dContactSoftCFM) ? c.surface.soft_cfm : world.cfm;
    out.rows.push_back(normal);
    // mu is unbounded on every contact (materials.hpp): two free friction rows.
    Eigen::Vector3d t1, t2;
    plane_space(n, t1, t2);
    ConstraintRow friction;
    friction.j1 = row(t1, arm.cross(t1));
    friction.cfm = (mode & dContactSlip1) ? c.surface.slip1 : world.cfm;
    out.rows.push_back(friction);
    friction.j1 = row(t2, arm.cross(t2));
    friction.cfm = (mode & dContactSlip2) ? c.surface.slip2 : world.cfm;
    out.rows.push_back(friction);
  }
  return true;
}

}  // namespace ssl::standin
