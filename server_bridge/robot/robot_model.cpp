#include "server_bridge/robot/robot_model.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/config/xml_document.hpp"

namespace ssl::server_bridge {

std::string_view robot_model_schema();
std::string_view nao_type0_xml();
std::string_view nao_type1_xml();
std::string_view nao_type2_xml();
std::string_view nao_type3_xml();
std::string_view nao_type4_xml();

namespace {

using core::XmlElement;

const core::XmlSchema& schema() {
  static const core::XmlSchema s = core::XmlSchema::from_text(robot_model_schema(), "robot_model.xsd");
  return s;
}

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> names;
  std::istringstream in(list);
  for (std::string n; in >> n;) names.push_back(n);
  return names;
}

bool self_collision_box(const BodyModel& b) { return b.shape == BodyShape::kBox && b.collider != ColliderKind::kNone; }

double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

Eigen::Vector3d position(const XmlElement& e) {
  return {e.get<double>("x"), e.get<double>("y"), e.get<double>("z")};
}

BodyModel read_body(const XmlElement& e, const RobotModel& model) {
  BodyModel b;
  b.name = e.get<std::string>("name");
  if (model.body_index(b.name) >= 0) e.fail("duplicate body '" + b.name + "'");
  if (auto parent = e.find_attribute("parent")) {
    b.parent = model.body_index(*parent);
    if (b.parent < 0) e.fail("parent body '" + *parent + "' is not defined above '" + b.name + "'");
  } else if (!model.bodies.empty()) {
    e.fail("only the first body may have no parent");
  }
  b.mass_kg = e.get<double>("mass");
  const std::string shape = e.get<std::string>("shape");
  if (shape == "box") {
    b.shape = BodyShape::kBox;
    b.box_size_m = {e.get<double>("sx"), e.get<double>("sy"), e.get<double>("sz")};
  } else if (shape == "sphere") {
    b.shape = BodyShape::kSphere;
    b.radius_m = e.get<double>("radius");
  } else {
    b.shape = BodyShape::kCapsule;
    b.radius_m = e.get<double>("radius");
    b.length_m = e.get<double>("length");
  }
  b.centre_m = position(e);
  const std::string collider = e.get<std::string>("collider");
  b.collider = collider == "robot" ? ColliderKind::kRobot : collider == "foot" ? ColliderKind::kFoot : ColliderKind::kNone;
  if (auto list = e.find_attribute("not_collide_with")) {
    if (!self_collision_box(b)) e.fail("'" + b.name + "' is not a box with a collider: not_collide_with has no meaning");
    for (const auto& other : split_names(*list)) {
      // The real check is one-way: the later collider names the earlier one (protocol.md 13.7).
      const int i = model.body_index(other);
      if (i < 0) e.fail("not_collide_with body '" + other + "' is not defined above '" + b.name + "'");
      b.not_collide_with.push_back(i);
    }
  }
  return b;
}

JointModel read_joint(const XmlElement& e, const RobotModel& model) {
  JointModel j;
  const std::string perceptor = e.get<std::string>("perceptor");
  const std::string effector = e.get<std::string>("effector");
  const auto id = joint_from_perceptor(perceptor);
  if (!id) e.fail("unknown joint perceptor '" + perceptor + "'");
  if (joint_from_effector(effector) != id) {
    e.fail("effector '" + effector + "' does not belong to perceptor '" + perceptor + "' (expected '" +
           std::string(effector_name(*id)) + "')");
  }
  if (model.has_joint(*id)) e.fail("duplicate joint '" + perceptor + "'");
  j.id = *id;
  j.parent_body = model.body_index(e.get<std::string>("parent"));
  j.child_body = model.body_index(e.get<std::string>("child"));
  if (j.parent_body < 0 || j.child_body < 0) e.fail("joint '" + perceptor + "' names an undefined body");
  if (model.bodies[static_cast<std::size_t>(j.child_body)].parent != j.parent_body) {
    e.fail("joint '" + perceptor + "': body '" + model.bodies[static_cast<std::size_t>(j.child_body)].name +
           "' is not a child of '" + model.bodies[static_cast<std::size_t>(j.parent_body)].name + "'");
  }
  j.anchor_m = position(e);
  const Eigen::Vector3d axis(e.get<double>("ax"), e.get<double>("ay"), e.get<double>("az"));
  if (axis.norm() < 0.5) e.fail("joint '" + perceptor + "' has a degenerate axis");
  j.axis = axis.normalized();  // the files give 0.7071 for the hip, as the RSG does; ODE normalises too
  const double lo = e.get<double>("min_deg");
  const double hi = e.get<double>("max_deg");
  if (!(lo < hi)) e.fail("joint '" + perceptor + "': min_deg must be below max_deg");
  j.min_rad = deg_to_rad(lo);
  j.max_rad = deg_to_rad(hi);
  j.max_speed_rad_s = e.get<double>("max_speed_rad_s");
  return j;
}

RobotModel read_model(const core::XmlDocument& doc) {
  const auto root = doc.root();
  RobotModel model;
  model.name = root.get<std::string>("name");
  model.type = root.get<int>("type");
  model.spawn_torso_z_m = root.get<double>("spawn_torso_z");
  model.joint_index.fill(-1);
  for (const auto& e : root.children("body")) model.bodies.push_back(read_body(e, model));
  for (const auto& e : root.children("joint")) {
    model.joints.push_back(read_joint(e, model));
    model.joint_index[index_of(model.joints.back().id)] = static_cast<int>(model.joints.size() - 1);
  }
  // Every non-root body hangs on exactly one joint: the kinematic chain must be a tree of joints.
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    int count = 0;
    for (const auto& j : model.joints) count += j.child_body == static_cast<int>(b);
    if (count != 1) {
      root.fail("body '" + model.bodies[b].name + "' is the child of " + std::to_string(count) +
                " joints; expected exactly one");
    }
  }
  // Freeze effectors name joints, which are read after the bodies.
  std::size_t b = 0;
  for (const auto& e : root.children("body")) {
    BodyModel& body = model.bodies[b++];
    auto list = e.find_attribute("freeze_effectors");
    if (!list) continue;
    if (!self_collision_box(body)) e.fail("'" + body.name + "' is not a box with a collider: freeze_effectors has no meaning");
    for (const auto& effector : split_names(*list)) {
      const auto id = joint_from_effector(effector);
      if (!id || !model.has_joint(*id)) e.fail("freeze effector '" + effector + "' is not a joint of this robot");
      body.freeze_joints.push_back(*id);
    }
  }
  const auto camera = root.child("camera");
  model.camera_body = model.body_index(camera.get<std::string>("body"));
  if (model.camera_body < 0) camera.fail("camera body is not defined");
  for (const auto& e : root.children("touch")) {
    TouchSensorModel t{e.get<std::string>("name"), model.body_index(e.get<std::string>("body"))};
    if (t.body < 0) e.fail("touch sensor body is not defined");
    model.touch_sensors.push_back(std::move(t));
  }
  return model;
}

}  // namespace

int RobotModel::body_index(std::string_view body_name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == body_name) return static_cast<int>(i);
  }
  return -1;
}

double RobotModel::total_mass_kg() const {
  double m = 0;
  for (const auto& b : bodies) m += b.mass_kg;
  return m;
}

RobotModel load_robot_model(const std::filesystem::path& file) {
  return read_model(core::XmlDocument::load(file, schema()));
}

RobotModel parse_robot_model(std::string_view xml, std::string source_name) {
  return read_model(core::XmlDocument::parse(xml, std::move(source_name), schema()));
}

const RobotModel& nao_model(int type) {
  static const std::array<RobotModel, kNaoTypeCount> models{
      parse_robot_model(nao_type0_xml(), "nao_type0.xml"), parse_robot_model(nao_type1_xml(), "nao_type1.xml"),
      parse_robot_model(nao_type2_xml(), "nao_type2.xml"), parse_robot_model(nao_type3_xml(), "nao_type3.xml"),
      parse_robot_model(nao_type4_xml(), "nao_type4.xml")};
  if (type < 0 || type >= kNaoTypeCount) throw std::out_of_range("no NAO hetero type " + std::to_string(type));
  return models[static_cast<std::size_t>(type)];
}

}  // namespace ssl::server_bridge
