#include "server_bridge/standin/physics/physics_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "server_bridge/standin/physics/ode_eigen.hpp"
#include "server_bridge/standin/physics/robot_constraints.hpp"

namespace ssl::standin {

using server_bridge::BodyShape;
using server_bridge::ColliderKind;
using server_bridge::JointId;
using server_bridge::RobotModel;

struct PhysicsWorld::GeomInfo {
  enum class Kind { kStatic, kField, kBall, kRobot, kGoalBox };
  Kind kind = Kind::kStatic;
  MaterialId material = MaterialId::kDefault;
  int robot = -1;
  int body = -1;
  int touch_sensor = -1;
  int goal = -1;  // a GoalBox: 0 left, 1 right
};

namespace {

constexpr double kRobotLinearDrag = 0.01;  // protocol.md 13.4: DragController on every robot body
constexpr double kRobotAngularDrag = 0.01;
constexpr double kBallLinearDrag = 0.01;  // protocol.md 13.6
constexpr double kBallAngularDrag = 0.00005;
const Eigen::Vector3d kGravity(0, 0, -9.81);
constexpr double kWorldCfm = 1e-5;
constexpr double kWorldErp = 0.2;  // ODE's default; the real server never sets it
constexpr double kSurfaceLayerM = 0.001;
constexpr double kAutoDisableThreshold = 0.01;  // m/s and rad/s, ODE's defaults
constexpr int kAutoDisableSteps = 10;

void set_rotation(dBodyID b, const Eigen::Matrix3d& m) {
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0;
  }
  dBodySetRotation(b, r);
}

void zero_velocity(dBodyID b) {
  dBodySetLinearVel(b, 0, 0, 0);
  dBodySetAngularVel(b, 0, 0, 0);
}

}  // namespace

PhysicsWorld::PhysicsWorld() {
  ensure_ode_initialised();
  // A step machinery of the world's own: without one, every world steps through ODE's single
  // default one, which is not thread-safe, and two stand-ins stepping at once on different
  // threads of one process corrupt it and abort.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  if (!threading_) throw std::runtime_error("ODE could not allocate a threading implementation for a world");
  world_ = dWorldCreate();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, kGravity.x(), kGravity.y(), kGravity.z());
  dWorldSetCFM(world_, kWorldCfm);
  dWorldSetERP(world_, kWorldErp);
  dWorldSetAutoDisableFlag(world_, 1);
  dWorldSetAutoDisableLinearThreshold(world_, kAutoDisableThreshold);
  dWorldSetAutoDisableAngularThreshold(world_, kAutoDisableThreshold);
  dWorldSetAutoDisableSteps(world_, kAutoDisableSteps);
  dWorldSetAutoDisableTime(world_, 0);
  dWorldSetAutoDisableAverageSamplesCount(world_, 1);
  dWorldSetContactSurfaceLayer(world_, kSurfaceLayerM);
  space_ = dHashSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);

  dGeomID field = dCreatePlane(space_, 0, 0, 1, 0);
  geom_infos_.push_back({GeomInfo::Kind::kField, MaterialId::kField});
  dGeomSetData(field, &geom_infos_.back());

  // Walls 1 m thick reaching 0.5 m up, 9.99 m behind the goal lines and 15 m beyond the sidelines.
  make_static_box({-24.99, 0, 0}, {1, 51, 1});
  make_static_box({24.99, 0, 0}, {1, 51, 1});
  make_static_box({0, 25, 0}, {50.98, 1, 1});
  make_static_box({0, -25, 0}, {50.98, 1, 1});
  // Goals (protocol.md 13.2): side posts over the full depth, back wall, top plate, and the
  // GoalBox: depth and width one ball diameter short of the goal's, not solid, it only records
  // the ball touching it (a RecorderHandler), which is the referee's first goal test.
  for (const double s : {-1.0, 1.0}) {
    dGeomID box = dCreateBox(space_, 0.6 - 2 * kBallRadiusM, 2.1 - 2 * kBallRadiusM, 0.8);
    dGeomSetPosition(box, s * 15.3, 0, 0.4);
    GeomInfo goal_box{GeomInfo::Kind::kGoalBox, MaterialId::kDefault};
    goal_box.goal = s < 0 ? 0 : 1;
    geom_infos_.push_back(goal_box);
    dGeomSetData(box, &geom_infos_.back());
    make_static_box({s * 15.3, 1.07, 0.4}, {0.6, 0.04, 0.8});
    make_static_box({s * 15.3, -1.07, 0.4}, {0.6, 0.04, 0.8});
    make_static_box({s * 15.58, 0, 0.4}, {0.04, 2.1, 0.8});
    make_static_box({s * 15.3, 0, 0.82}, {0.6, 2.18, 0.04});
  }

  ball_ = dBodyCreate(world_);
  dMass mass;
  dMassSetSphereTotal(&mass, kBallMassKg, kBallRadiusM);
  dBodySetMass(ball_, &mass);
  dBodySetPosition(ball_, 0, 0, kBallRadiusM);
  dGeomID ball_geom = dCreateSphere(space_, kBallRadiusM);
  dGeomSetBody(ball_geom, ball_);
  geom_infos_.push_back({GeomInfo::Kind::kBall, MaterialId::kBall});
  dGeomSetData(ball_geom, &geom_infos_.back());
}

PhysicsWorld::~PhysicsWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // destroys the geoms and sub-spaces it holds (cleanup is on by default)
  dWorldDestroy(world_);  // and with it every body and joint
  dThreadingFreeImplementation(threading_);
}

void PhysicsWorld::make_static_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  dGeomID g = dCreateBox(space_, size.x(), size.y(), size.z());
  dGeomSetPosition(g, centre.x(), centre.y(), centre.z());
  geom_infos_.push_back({GeomInfo::Kind::kStatic, MaterialId::kDefault});
  dGeomSetData(g, &geom_infos_.back());
}

PhysicsWorld::GeomInfo* PhysicsWorld::info(dGeomID g) const { return static_cast<GeomInfo*>(dGeomGetData(g)); }

int PhysicsWorld::add_robot(const RobotModel& model, const Eigen::Vector3d& torso_m) {
  const int id = static_cast<int>(robots_.size());
  auto r = std::make_unique<RobotBody>();
  r->model = &model;
  r->space = dHashSpaceCreate(space_);
  r->bodies.resize(model.bodies.size());
  r->geoms.resize(model.bodies.size(), nullptr);
  r->touch.resize(model.touch_sensors.size());
  for (std::size_t t = 0; t < model.touch_sensors.size(); ++t) r->touch[t].body = model.touch_sensors[t].body;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const auto& part = model.bodies[i];
    dBodyID b = dBodyCreate(world_);
    const Eigen::Vector3d p = torso_m + part.centre_m;
    dBodySetPosition(b, p.x(), p.y(), p.z());
    dMass mass;
    dGeomID geom = nullptr;
    switch (part.shape) {
      case BodyShape::kBox:
        dMassSetBoxTotal(&mass, part.mass_kg, part.box_size_m.x(), part.box_size_m.y(), part.box_size_m.z());
        if (part.collider != ColliderKind::kNone) {
          geom = dCreateBox(r->space, part.box_size_m.x(), part.box_size_m.y(), part.box_size_m.z());
        }
        break;
      case BodyShape::kSphere:
        dMassSetSphereTotal(&mass, part.mass_kg, part.radius_m);
        if (part.collider != ColliderKind::kNone) geom = dCreateSphere(r->space, part.radius_m);
        break;
      case BodyShape::kCapsule:
        dMassSetCapsuleTotal(&mass, part.mass_kg, 3, part.radius_m, part.length_m);
        if (part.collider != ColliderKind::kNone) geom = dCreateCapsule(r->space, part.radius_m, part.length_m);
        break;
    }
    dBodySetMass(b, &mass);
    r->bodies[i] = b;
    if (geom) {
      dGeomSetBody(geom, b);
      GeomInfo gi{GeomInfo::Kind::kRobot, part.collider == ColliderKind::kFoot ? MaterialId::kFoot : MaterialId::kRobot,
                  id, static_cast<int>(i), -1};
      for (std::size_t t = 0; t < model.touch_sensors.size(); ++t) {
        if (model.touch_sensors[t].body == static_cast<int>(i)) gi.touch_sensor = static_cast<int>(t);
      }
      geom_infos_.push_back(gi);
      dGeomSetData(geom, &geom_infos_.back());
      r->geoms[i] = geom;
    }
  }
  for (const auto& jm : model.joints) {
    dJointID j = dJointCreateHinge(world_, nullptr);
    dJointAttach(j, r->bodies[static_cast<std::size_t>(jm.child_body)], r->bodies[static_cast<std::size_t>(jm.parent_body)]);
    const Eigen::Vector3d anchor = torso_m + jm.anchor_m;
    dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(j, jm.axis.x(), jm.axis.y(), jm.axis.z());
    // protocol.md 13.5: one motor per joint, active from the start with velocity 0.
    dJointSetHingeParam(j, dParamLoStop, jm.min_rad);
    dJointSetHingeParam(j, dParamHiStop, jm.max_rad);
    dJointSetHingeParam(j, dParamFMax, 10);
    dJointSetHingeParam(j, dParamVel, 0);
    dJointSetHingeParam(j, dParamCFM, 1e-8);
    dJointSetHingeParam(j, dParamStopCFM, 1e-8);
    dJointSetHingeParam(j, dParamStopERP, 0.8);
    dJointSetHingeParam(j, dParamFudgeFactor, 1e-5);
    dJointSetHingeParam(j, dParamBounce, 1);
    const auto k = server_bridge::index_of(jm.id);
    r->joints[k] = j;
    // The bodies are axis-aligned at spawn, so their frames are the world's shifted.
    HingeFrames& f = r->hinge_frames[k];
    f.child = jm.child_body;
    f.parent = jm.parent_body;
    f.anchor_child = anchor - to_eigen(dBodyGetPosition(r->bodies[static_cast<std::size_t>(jm.child_body)]));
    f.anchor_parent =
        anchor - to_eigen(dBodyGetPosition(r->bodies[static_cast<std::size_t>(jm.parent_body)]));
    f.axis_child = f.axis_parent = jm.axis.normalized();
    dJointID link = dJointCreateNull(world_, nullptr);
    dJointAttach(link, r->bodies[static_cast<std::size_t>(jm.child_body)],
                 r->bodies[static_cast<std::size_t>(jm.parent_body)]);
    r->island_links[k] = link;
  }
  // The robots' auto-disable is run by step() itself (it must know, before ODE steps, which
  // bodies ODE will put to sleep); ODE keeps it for the ball.
  for (dBodyID b : r->bodies) dBodySetAutoDisableFlag(b, 0);
  r->idle_steps_left.assign(r->bodies.size(), kAutoDisableSteps);
  robots_.push_back(std::move(r));
  return id;
}

void PhysicsWorld::remove_robot(int robot) {
  auto& r = robots_.at(static_cast<std::size_t>(robot));
  if (!r) return;
  for (dJointID j : r->joints) {
    if (j) dJointDestroy(j);
  }
  for (dJointID j : r->island_links) {
    if (j) dJointDestroy(j);
  }
  dSpaceDestroy(r->space);  // its geoms go with it
  for (dBodyID b : r->bodies) dBodyDestroy(b);
  r.reset();
}

bool PhysicsWorld::has_robot(int robot) const {
  return robot >= 0 && static_cast<std::size_t>(robot) < robots_.size() && robots_[static_cast<std::size_t>(robot)];
}

void PhysicsWorld::command_joint(int robot, JointId joint, double velocity_rad_s) {
  RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  const dJointID j = r.joints[server_bridge::index_of(joint)];
  const auto* jm = r.model->joint(joint);
  if (!j || !jm || !std::isfinite(velocity_rad_s)) return;
  double v = std::clamp(velocity_rad_s, -jm->max_speed_rad_s, jm->max_speed_rad_s);
  if (r.frozen[server_bridge::index_of(joint)]) v = 0;
  // The 0.7.2+ "exploding toes" fix: compared in degrees, strictly inside the stops.
  constexpr double kToDeg = 180.0 / 3.14159265358979323846;
  const double angle_deg = dJointGetHingeAngle(j) * kToDeg;
  if (angle_deg > jm->min_rad * kToDeg && angle_deg < jm->max_rad * kToDeg) {
    dJointSetHingeParam(j, dParamVel, v);
    r.commanded_rad_s[server_bridge::index_of(joint)] = v;
  }
  if (velocity_rad_s != 0) wake(r, r.hinge_frames[server_bridge::index_of(joint)].child);
}

void PhysicsWorld::wake(RobotBody& r, int body) {
  dBodyEnable(r.bodies[static_cast<std::size_t>(body)]);
  r.idle_steps_left[static_cast<std::size_t>(body)] = kAutoDisableSteps;  // as dBodyEnable resets ODE's
}

std::optional<double> PhysicsWorld::joint_angle_rad(int robot, JointId joint) const {
  const RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  const dJointID j = r.joints[server_bridge::index_of(joint)];
  if (!j) return std::nullopt;
  return dJointGetHingeAngle(j);
}

void PhysicsWorld::set_frozen(int robot, JointId joint, bool frozen) {
  robots_.at(static_cast<std::size_t>(robot))->frozen[server_bridge::index_of(joint)] = frozen;
}

void PhysicsWorld::move_robot(int robot, const Eigen::Vector3d& torso_m, double yaw_rad) {
  RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  const Eigen::Vector3d old_p = to_eigen(dBodyGetPosition(r.torso()));
  const Eigen::Matrix3d old_r = rotation_of(r.torso());
  const Eigen::Matrix3d new_r = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d delta = new_r * old_r.transpose();
  for (dBodyID b : r.bodies) {
    const Eigen::Vector3d p = torso_m + delta * (to_eigen(dBodyGetPosition(b)) - old_p);
    const Eigen::Matrix3d rot = delta * rotation_of(b);
    dBodySetPosition(b, p.x(), p.y(), p.z());
    set_rotation(b, rot);
    zero_velocity(b);
  }
  r.previous_torso_velocity.setZero();
}

void PhysicsWorld::translate_robot(int robot, const Eigen::Vector3d& torso_m) {
  RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  const Eigen::Vector3d delta = torso_m - to_eigen(dBodyGetPosition(r.torso()));
  for (dBodyID b : r.bodies) {
    const Eigen::Vector3d p = to_eigen(dBodyGetPosition(b)) + delta;
    dBodySetPosition(b, p.x(), p.y(), p.z());
    zero_velocity(b);
  }
}

namespace {
// Far beyond anything a robot does (a falling torso moves a few m/s, a joint turns under 10
// rad/s), far below where ODE's integration overflows.
constexpr double kRunawaySpeedM_S = 50, kRunawaySpinRad_S = 1000;

bool finite(const dReal* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

bool runaway(dBodyID b) {
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  if (!finite(v, 3) || !finite(w, 3) || !finite(dBodyGetPosition(b), 3) || !finite(dBodyGetQuaternion(b), 4))
    return true;
  return to_eigen(v).norm() > kRunawaySpeedM_S || to_eigen(w).norm() > kRunawaySpinRad_S;
}
}  // namespace

void PhysicsWorld::save_poses() {
  before_step_.resize(robots_.size());
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (!robots_[i]) continue;
    auto& saved = before_step_[i];
    saved.resize(robots_[i]->bodies.size());
    for (std::size_t k = 0; k < saved.size(); ++k) {
      const dReal* p = dBodyGetPosition(robots_[i]->bodies[k]);
      const dReal* q = dBodyGetQuaternion(robots_[i]->bodies[k]);
      saved[k] = {{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
    }
  }
}

void PhysicsWorld::restore_runaway_robots() {
  restored_.clear();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (!robots_[i]) continue;
    auto& bodies = robots_[i]->bodies;
    if (std::none_of(bodies.begin(), bodies.end(), runaway)) continue;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const SavedPose& s = before_step_[i][k];
      dBodySetPosition(bodies[k], s.position[0], s.position[1], s.position[2]);
      const dQuaternion q = {s.quaternion[0], s.quaternion[1], s.quaternion[2], s.quaternion[3]};
      dBodySetQuaternion(bodies[k], q);
      dBodySetLinearVel(bodies[k], 0, 0, 0);
      dBodySetAngularVel(bodies[k], 0, 0, 0);
    }
    robots_[i]->previous_torso_velocity.setZero();
    restored_.push_back(static_cast<int>(i));
  }
  if (runaway(ball_)) {
    dBodySetLinearVel(ball_, 0, 0, 0);
    dBodySetAngularVel(ball_, 0, 0, 0);
    if (!finite(dBodyGetPosition(ball_), 3) || !finite(dBodyGetQuaternion(ball_), 4)) {
      dBodySetPosition(ball_, 0, 0, kBallRadiusM);
      const dQuaternion q = {1, 0, 0, 0};
      dBodySetQuaternion(ball_, q);
    }
  }
}

void PhysicsWorld::set_body_velocity(int robot, int body, const Eigen::Vector3d& linear_m_s,
                                     const Eigen::Vector3d& angular_rad_s) {
  RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  const dBodyID b = r.bodies.at(static_cast<std::size_t>(body));
  dBodySetLinearVel(b, linear_m_s.x(), linear_m_s.y(), linear_m_s.z());
  dBodySetAngularVel(b, angular_rad_s.x(), angular_rad_s.y(), angular_rad_s.z());
  wake(r, body);
}

BodyPose PhysicsWorld::body_pose(int robot, int body) const {
  const RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  const dBodyID b = r.bodies.at(static_cast<std::size_t>(body));
  return {to_eigen(dBodyGetPosition(b)), rotation_of(b)};
}

BodyState PhysicsWorld::body_state(int robot, int body) const {
  const dBodyID b = robots_.at(static_cast<std::size_t>(robot))->bodies.at(static_cast<std::size_t>(body));
  const dReal* q = dBodyGetQuaternion(b);
  return {to_eigen(dBodyGetPosition(b)), Eigen::Vector4d(q[0], q[1], q[2], q[3]),
          to_eigen(dBodyGetLinearVel(b)), to_eigen(dBodyGetAngularVel(b))};
}

void PhysicsWorld::set_body_state(int robot, int body, const BodyState& s) {
  RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  const dBodyID b = r.bodies.at(static_cast<std::size_t>(body));
  dBodySetPosition(b, s.position_m.x(), s.position_m.y(), s.position_m.z());
  const dQuaternion q = {s.quaternion[0], s.quaternion[1], s.quaternion[2], s.quaternion[3]};
  dBodySetQuaternion(b, q);
  dBodySetLinearVel(b, s.linear_m_s.x(), s.linear_m_s.y(), s.linear_m_s.z());
  dBodySetAngularVel(b, s.angular_rad_s.x(), s.angular_rad_s.y(), s.angular_rad_s.z());
  wake(r, body);
}

Eigen::Vector3d PhysicsWorld::gyro_rad_s(int robot) const {
  const RobotBody& r = *robots_.at(static_cast<std::size_t>(robot));
  return rotation_of(r.torso()).transpose() * to_eigen(dBodyGetAngularVel(r.torso()));
}

void PhysicsWorld::set_ball_position(const Eigen::Vector3d& p) {
  dBodySetPosition(ball_, p.x(), p.y(), p.z());
  dBodyEnable(ball_);
}

void PhysicsWorld::set_ball_velocity(const Eigen::Vector3d& v) {
  dBodySetLinearVel(ball_, v.x(), v.y(), v.z());
  dBodySetAngularVel(ball_, 0, 0, 0);
  dBodyEnable(ball_);
}

void PhysicsWorld::place_ball(const Eigen::Vector3d& p) {
  dBodySetPosition(ball_, p.x(), p.y(), p.z());
  zero_velocity(ball_);
  dBodyEnable(ball_);
}

Eigen::Vector3d PhysicsWorld::torso_velocity_m_s(int robot) const {
  return to_eigen(dBodyGetLinearVel(robots_.at(static_cast<std::size_t>(robot))->torso()));
}

Eigen::AlignedBox3d PhysicsWorld::collider_bounds(int robot) const {
  Eigen::AlignedBox3d box;
  for (dGeomID g : robots_.at(static_cast<std::size_t>(robot))->geoms) {
    if (!g) continue;
    dReal aabb[6];
    dGeomGetAABB(g, aabb);
    box.extend(Eigen::Vector3d(aabb[0], aabb[2], aabb[4]));
    box.extend(Eigen::Vector3d(aabb[1], aabb[3], aabb[5]));
  }
  return box;
}

Eigen::Vector3d PhysicsWorld::ball_position() const { return to_eigen(dBodyGetPosition(ball_)); }
Eigen::Vector3d PhysicsWorld::ball_velocity() const { return to_eigen(dBodyGetLinearVel(ball_)); }

void PhysicsWorld::near_callback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<PhysicsWorld*>(data);
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    // A robot's own space is never collided with itself: no self-collision in ODE (13.2).
    dSpaceCollide2(a, b, data, &PhysicsWorld::near_callback);
    return;
  }
  self->collide_pair(a, b);
}

void PhysicsWorld::collide_pair(dGeomID a, dGeomID b) {
  GeomInfo* ia = info(a);
  GeomInfo* ib = info(b);
  if (!ia || !ib) return;
  if (ia->kind == GeomInfo::Kind::kGoalBox || ib->kind == GeomInfo::Kind::kGoalBox) {
    // Only the ball is looked for in the GoalBox; nothing there is solid.
    const GeomInfo* box = ia->kind == GeomInfo::Kind::kGoalBox ? ia : ib;
    const GeomInfo* other = box == ia ? ib : ia;
    if (other->kind != GeomInfo::Kind::kBall) return;
    dContactGeom probe;
    if (dCollide(a, b, 1, &probe, sizeof(dContactGeom)) > 0) ball_in_goal_box_[static_cast<std::size_t>(box->goal)] = true;
    return;
  }
  const bool a_static = ia->kind == GeomInfo::Kind::kStatic || ia->kind == GeomInfo::Kind::kField;
  const bool b_static = ib->kind == GeomInfo::Kind::kStatic || ib->kind == GeomInfo::Kind::kField;
  if (a_static && b_static) return;
  if (ia->kind == GeomInfo::Kind::kRobot && ib->kind == GeomInfo::Kind::kRobot &&
      (!robots_[static_cast<std::size_t>(ia->robot)]->collides_with_robots ||
       !robots_[static_cast<std::size_t>(ib->robot)]->collides_with_robots)) {
    return;
  }
  // Moving geoms come first against static ones, as ODE's hash space passes them against the
  // plane; this is what makes the foot the contact's first body on the ground (13.2).
  if (a_static) {
    std::swap(a, b);
    std::swap(ia, ib);
  }
  std::array<dContact, 4> contact{};
  const int n = dCollide(a, b, static_cast<int>(contact.size()), &contact[0].geom, sizeof(dContact));
  if (n <= 0) return;
  const ContactSurface s = mix(material(ia->material), material(ib->material));
  dBodyID body_a = dGeomGetBody(a);
  dBodyID body_b = dGeomGetBody(b);
  const bool ball_touch = (ia->kind == GeomInfo::Kind::kBall && ib->kind == GeomInfo::Kind::kRobot) ||
                          (ib->kind == GeomInfo::Kind::kBall && ia->kind == GeomInfo::Kind::kRobot);
  if (ball_touch) {
    const GeomInfo* robot_part = ia->kind == GeomInfo::Kind::kRobot ? ia : ib;
    robots_[static_cast<std::size_t>(robot_part->robot)]->touched_ball = true;
  }
  if (ia->kind == GeomInfo::Kind::kRobot && ib->kind == GeomInfo::Kind::kRobot) {
    // The AgentCollisionHandlers that hear of it: every robot collider but the feet and toes.
    const int handlers = (ia->touch_sensor < 0 ? 1 : 0) + (ib->touch_sensor < 0 ? 1 : 0);
    for (int i = 0; handlers > 0 && i < n; ++i) {
      const dContactGeom& g = contact[static_cast<std::size_t>(i)].geom;
      robot_contacts_.push_back({ia->robot, ib->robot, Eigen::Vector3d(g.pos[0], g.pos[1], g.pos[2]), handlers});
    }
  }
  // A robot touching anything that moves is stepped by ODE with everything it touches.
  const bool against_static = a_static || b_static;  // the static one is b now
  for (const GeomInfo* g : {ia, ib}) {
    if (g->kind == GeomInfo::Kind::kRobot && !against_static)
      needs_ode_[static_cast<std::size_t>(g->robot)] = 1;
  }
  for (int i = 0; i < n; ++i) {
    dContact& c = contact[static_cast<std::size_t>(i)];
    c.surface.mode = 0;
    c.surface.mu = dInfinity;
    if (s.bounce) {
      c.surface.mode |= dContactBounce;
      c.surface.bounce = s.bounce_value;
      c.surface.bounce_vel = s.bounce_velocity;
    }
    if (s.soft_erp) {
      c.surface.mode |= dContactSoftERP;
      c.surface.soft_erp = s.erp;
    }
    if (s.soft_cfm) {
      c.surface.mode |= dContactSoftCFM;
      c.surface.soft_cfm = s.cfm;
    }
    if (s.slip) {
      c.surface.mode |= dContactSlip1 | dContactSlip2;
      c.surface.slip1 = s.slip_value;
      c.surface.slip2 = s.slip_value;
    }
    PendingContact p;
    p.contact = c;
    p.body_a = body_a;
    p.body_b = body_b;
    p.robot = ia->kind == GeomInfo::Kind::kRobot ? ia->robot : -1;
    p.body = ia->body;
    p.touch_sensor = ia->touch_sensor;
    pending_.push_back(p);
  }
}

Eigen::Vector3d PhysicsWorld::contact_point(const PendingContact& p) {
  return {p.contact.geom.pos[0], p.contact.geom.pos[1], p.contact.geom.pos[2]};
}

void PhysicsWorld::create_contact_joint(const PendingContact& p) {
  dJointID j = dJointCreateContact(world_, contacts_, &p.contact);
  dJointAttach(j, p.body_a, p.body_b);
  ++contacts_last_step_;
  // The foot's handler creates the joint, and measures it, only as the pair's first geom.
  if (p.touch_sensor >= 0) {
    feedback_.emplace_back();
    dJointSetFeedback(j, &feedback_.back());
    foot_feedback_.push_back({p.robot, p.touch_sensor, true, &feedback_.back(), contact_point(p)});
    ++robots_[static_cast<std::size_t>(p.robot)]->touch[static_cast<std::size_t>(p.touch_sensor)].contacts;
  }
}

void PhysicsWorld::auto_disable_robots() {
  // ODE's rule (util.cpp dInternalHandleAutoDisabling, one velocity sample): a body idle for
  // kAutoDisableSteps steps in a row is disabled and stopped; the island step then wakes it
  // again if anything it is joined to is awake.
  constexpr double kThreshold2 = kAutoDisableThreshold * kAutoDisableThreshold;
  for (auto& r : robots_) {
    if (!r) continue;
    for (std::size_t i = 0; i < r->bodies.size(); ++i) {
      const dBodyID b = r->bodies[i];
      if (!dBodyIsEnabled(b)) continue;
      const Eigen::Vector3d v = to_eigen(dBodyGetLinearVel(b)), w = to_eigen(dBodyGetAngularVel(b));
      const bool idle = !(v.squaredNorm() > kThreshold2) && !(w.squaredNorm() > kThreshold2);
      int& left = r->idle_steps_left[i];
      left = idle ? left - 1 : kAutoDisableSteps;
      if (left <= 0) {
        dBodyDisable(b);
        zero_velocity(b);
      }
    }
  }
}

bool PhysicsWorld::step_robot_by_tree(std::size_t robot) {
  RobotBody& r = *robots_[robot];
  static_contacts_.clear();
  for (const auto& p : pending_) {
    if (p.robot == static_cast<int>(robot)) static_contacts_.push_back({p.body, p.contact});
  }
  const WorldConstants world{kGravity, kWorldErp, kWorldCfm, kSurfaceLayerM};
  if (!build_robot_problem(r, static_contacts_, world, kStepS, problem_) ||
      !tree_solver_.solve(problem_.bodies, problem_.groups, problem_.rows, kStepS)) {
    return false;
  }
  const auto& forces = tree_solver_.constraint_force();
  const auto& lambda = tree_solver_.row_lambda();
  for (std::size_t b = 0; b < r.bodies.size(); ++b) {
    const Vector6d& f = forces[b];
    const Eigen::Vector3d torque = f.tail<3>() + problem_.stop_torque[b];
    dBodyAddForce(r.bodies[b], f.x(), f.y(), f.z());
    dBodyAddTorque(r.bodies[b], torque.x(), torque.y(), torque.z());
  }
  // The feet's contacts: their three rows' force on the foot, as ODE's feedback gives it.
  std::size_t row = static_cast<std::size_t>(problem_.first_contact_row);
  for (const auto& p : pending_) {
    if (p.robot != static_cast<int>(robot)) continue;
    ++contacts_last_step_;
    if (p.touch_sensor >= 0) {
      Eigen::Vector3d force = Eigen::Vector3d::Zero();
      for (std::size_t k = row; k < row + 3; ++k) force += lambda[k] * problem_.rows[k].j1.head<3>();
      feedback_.emplace_back();
      feedback_.back().f1[0] = force.x();
      feedback_.back().f1[1] = force.y();
      feedback_.back().f1[2] = force.z();
      foot_feedback_.push_back({p.robot, p.touch_sensor, true, &feedback_.back(), contact_point(p)});
      ++r.touch[static_cast<std::size_t>(p.touch_sensor)].contacts;
    }
    row += 3;
  }
  // Their rows are in the forces just added: ODE integrates the robot without them.
  for (dJointID j : r.joints) {
    if (j) dJointDisable(j);
  }
  return true;
}

void PhysicsWorld::step() {
  // Pre-physics pass (13.1): drag, accelerometer, clear the contact lists.
  for (auto& r : robots_) {
    if (!r) continue;
    for (dBodyID b : r->bodies) {
      if (!dBodyIsEnabled(b)) continue;
      const Eigen::Vector3d v = to_eigen(dBodyGetLinearVel(b));
      const Eigen::Vector3d w = to_eigen(dBodyGetAngularVel(b));
      dBodyAddForce(b, -kRobotLinearDrag * v.x(), -kRobotLinearDrag * v.y(), -kRobotLinearDrag * v.z());
      dBodyAddTorque(b, -kRobotAngularDrag * w.x(), -kRobotAngularDrag * w.y(), -kRobotAngularDrag * w.z());
    }
    const Eigen::Vector3d v_torso = to_eigen(dBodyGetLinearVel(r->torso()));
    const Eigen::Vector3d a_world = (v_torso - r->previous_torso_velocity) / kStepS - kGravity;
    r->accelerometer_m_s2 = rotation_of(r->torso()).transpose() * a_world;
    r->previous_torso_velocity = v_torso;
    for (auto& t : r->touch) t.contacts = 0;
    r->touched_ball = false;
  }
  if (dBodyIsEnabled(ball_)) {
    const Eigen::Vector3d v = ball_velocity();
    const Eigen::Vector3d w = to_eigen(dBodyGetAngularVel(ball_));
    dBodyAddForce(ball_, -kBallLinearDrag * v.x(), -kBallLinearDrag * v.y(), -kBallLinearDrag * v.z());
    dBodyAddTorque(ball_, -kBallAngularDrag * w.x(), -kBallAngularDrag * w.y(), -kBallAngularDrag * w.z());
  }
  contacts_last_step_ = 0;
  robot_contacts_.clear();
  ball_in_goal_box_ = {false, false};
  pending_.clear();
  needs_ode_.assign(robots_.size(), 0);
  dSpaceCollide(space_, this, &PhysicsWorld::near_callback);
  auto_disable_robots();
  // A robot that is awake and touches only the static world is solved here, hinge by hinge
  // over its tree; ODE then integrates it with its hinges left out (their rows are in the
  // forces added). Anything else, and a robot the pivoting cannot settle, ODE steps whole.
  by_tree_.assign(robots_.size(), 0);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const auto& r = robots_[i];
    if (!r || !use_tree_solver_ || needs_ode_[i]) continue;
    if (std::none_of(r->bodies.begin(), r->bodies.end(), [](dBodyID b) { return dBodyIsEnabled(b) != 0; }))
      continue;
    by_tree_[i] = step_robot_by_tree(i) ? 1 : 0;
  }
  for (const auto& p : pending_) {
    if (p.robot >= 0 && by_tree_[static_cast<std::size_t>(p.robot)]) continue;
    create_contact_joint(p);
  }
  save_poses();
  dWorldStep(world_, kStepS);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (!by_tree_[i]) continue;
    for (dJointID j : robots_[i]->joints) {
      if (j) dJointEnable(j);
    }
  }
  restore_runaway_robots();
  time_s_ += kStepS;

  // FRP (13.6): total force on the foot and the force-weighted contact centre, in the foot frame.
  struct Sum {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    double weight = 0;
  };
  std::vector<std::vector<Sum>> sums(robots_.size());
  for (const auto& f : foot_feedback_) {
    auto& per_robot = sums[static_cast<std::size_t>(f.robot)];
    per_robot.resize(robots_[static_cast<std::size_t>(f.robot)]->touch.size());
    Sum& s = per_robot[static_cast<std::size_t>(f.sensor)];
    const Eigen::Vector3d force = f.foot_is_body1 ? to_eigen(f.feedback->f1) : to_eigen(f.feedback->f2);
    s.force += force;
    s.weighted += f.point_m * force.norm();
    s.weight += force.norm();
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    auto& r = robots_[i];
    if (!r) continue;
    for (std::size_t t = 0; t < r->touch.size(); ++t) {
      TouchSensorState& ts = r->touch[t];
      if (ts.contacts == 0) {
        ts.measured = false;
        continue;
      }
      const Sum s = t < sums[i].size() ? sums[i][t] : Sum{};
      if (s.weight <= 0) continue;  // contacts without force (a sleeping foot): repeat the last value
      const dBodyID foot = r->bodies[static_cast<std::size_t>(ts.body)];
      const Eigen::Matrix3d rot = rotation_of(foot);
      const Eigen::Vector3d centre = s.weighted / s.weight;
      ts.centre_m = rot.transpose() * (centre - to_eigen(dBodyGetPosition(foot)));
      ts.force_n = rot.transpose() * s.force;
      ts.measured = true;
    }
  }
  dJointGroupEmpty(contacts_);
  feedback_.clear();
  foot_feedback_.clear();
}

}  // namespace ssl::standin
