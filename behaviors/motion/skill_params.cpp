#include "behaviors/motion/skill_params.hpp"

#include <array>
#include <numbers>
#include <stdexcept>

#include "core/config/xml_document.hpp"
#include "core/config/xml_schema.hpp"

namespace ssl::behaviors {

std::string_view skills_schema();
std::string_view skills_type0_xml();
std::string_view skills_type1_xml();
std::string_view skills_type2_xml();
std::string_view skills_type3_xml();
std::string_view skills_type4_xml();

namespace {

using core::XmlElement;

const core::XmlSchema& schema() {
  static const core::XmlSchema s = core::XmlSchema::from_text(skills_schema(), "skills.xsd");
  return s;
}

double rad(const XmlElement& e, std::string_view attr) { return e.get<double>(attr) * std::numbers::pi / 180.0; }

std::vector<Keyframe> read_frames(const XmlElement& parent) {
  std::vector<Keyframe> frames;
  for (const auto& f : parent.children("frame")) {
    Keyframe k;
    k.duration_s = f.get_in<double>("duration_s", 0.0, 10.0);
    for (const auto& j : f.children("joint")) {
      const auto id = server_bridge::joint_from_perceptor(j.attribute("name"));
      if (!id) j.fail("unknown joint '" + j.attribute("name") + "' (use perceptor names: hj1, raj1, rlj3, ...)");
      k.pose[*id] = rad(j, "deg");
    }
    frames.push_back(std::move(k));
  }
  return frames;
}

SkillParams read(const core::XmlDocument& doc) {
  const XmlElement root = doc.root();
  SkillParams p;
  p.type = root.get_in<int>("type", 0, 4);
  const auto c = root.child("control");
  p.control.gain_per_s = c.get_in<double>("gain_per_s", 0.0, 200.0);
  p.control.max_speed_rad_s = c.get_in<double>("max_speed_rad_s", 0.0, 10.0);
  p.control.feedforward = c.get_in_or<double>("feedforward", 0.0, 1.5, 0.0);
  p.walk_control = p.control;
  for (const auto& wc : root.children("walk_control")) {
    p.walk_control.gain_per_s = wc.get_in<double>("gain_per_s", 0.0, 200.0);
    p.walk_control.max_speed_rad_s = wc.get_in<double>("max_speed_rad_s", 0.0, 10.0);
    p.walk_control.lead_s = wc.get_in<double>("lead_s", 0.0, 0.1);
    p.walk_control.feedforward = wc.get_in_or<double>("feedforward", 0.0, 1.5, 0.0);
  }
  const auto po = root.child("posture");
  p.posture.foot_height_m = po.get_in<double>("foot_height_m", 0.1, 0.6);
  p.posture.foot_forward_m = po.get<double>("foot_forward_m");
  p.posture.foot_spread_m = po.get<double>("foot_spread_m");
  p.posture.torso_lean_rad = rad(po, "torso_lean_deg");
  p.posture.arm_pitch_rad = rad(po, "arm_pitch_deg");
  p.posture.arm_roll_rad = rad(po, "arm_roll_deg");
  p.posture.elbow_rad = rad(po, "elbow_deg");
  const auto w = root.child("walk");
  p.walk.step_period_s = w.get_in<double>("step_period_s", 0.04, 2.0);
  p.walk.double_support = w.get_in<double>("double_support", 0.0, 0.9);
  p.walk.lift_m = w.get_in<double>("lift_m", 0.0, 0.1);
  p.walk.sway_m = w.get_in<double>("sway_m", 0.0, 0.1);
  p.walk.max_forward_m = w.get_in<double>("max_forward_m", 0.0, 0.2);
  p.walk.max_backward_m = w.get_in<double>("max_backward_m", 0.0, 0.2);
  p.walk.max_side_m = w.get_in<double>("max_side_m", 0.0, 0.2);
  p.walk.max_turn_rad = rad(w, "max_turn_deg");
  p.walk.turn_in_place_rad = w.has_attribute("turn_in_place_deg")
                                 ? w.get_in<double>("turn_in_place_deg", 0.0, 60.0) * std::numbers::pi / 180.0
                                 : p.walk.max_turn_rad;
  p.walk.step_change_m = w.get_in<double>("step_change_m", 0.0, 0.2);
  p.walk.balance_gain = w.get<double>("balance_gain");
  for (const auto& f : root.children("fast_walk")) {
    auto& q = p.fast_walk;
    q.enabled = true;
    q.step_period_s = f.get_in<double>("step_period_s", 0.04, 2.0);
    q.double_support = f.get_in<double>("double_support", 0.0, 0.9);
    q.lift_m = f.get_in<double>("lift_m", 0.0, 0.1);
    q.sway_m = f.get_in<double>("sway_m", 0.0, 0.1);
    q.max_forward_m = f.get_in<double>("max_forward_m", 0.0, 0.3);
    q.step_change_m = f.get_in<double>("step_change_m", 0.0, 0.2);
    q.balance_gain = f.get<double>("balance_gain");
    q.foot_height_m = f.get_in<double>("foot_height_m", 0.1, 0.6);
    q.foot_forward_m = f.get<double>("foot_forward_m");
    q.foot_spread_m = f.get<double>("foot_spread_m");
    q.torso_lean_rad = rad(f, "torso_lean_deg");
    q.blend_per_step = f.get_in<double>("blend_per_step", 0.01, 1.0);
    q.speed_up_blend_per_step = f.get_in_or<double>("speed_up_blend_per_step", 0.01, 1.0, q.blend_per_step);
    q.speed_up_step_change_m = f.get_in_or<double>("speed_up_step_change_m", 0.0, 0.2, q.step_change_m);
    q.swing_flat = f.get_in_or<double>("swing_flat", 0.0, 0.95, 0.0);
    q.arm_swing_rad_per_m = f.get_in_or<double>("arm_swing_rad_per_m", -20.0, 20.0, 0.0);
    q.toe_off_rad = f.get_in_or<double>("toe_off_deg", 0.0, 40.0, 0.0) * std::numbers::pi / 180;
    q.toe_off_share = f.get_in_or<double>("toe_off_share", 0.05, 1.0, 0.3);
  }
  const auto h = root.child("head");
  p.head.scan_amplitude_rad = rad(h, "scan_amplitude_deg");
  p.head.scan_period_s = h.get_in<double>("scan_period_s", 0.1, 60.0);
  p.head.pitch_rad = rad(h, "pitch_deg");
  const auto a = root.child("approach");
  p.approach.position_tolerance_m = a.get<double>("position_tolerance_m");
  p.approach.heading_tolerance_rad = rad(a, "heading_tolerance_deg");
  p.approach.slow_down_m = a.get<double>("slow_down_m");
  if (a.has_attribute("slow_down_speed_m_s"))
    p.approach.slow_down_speed_m_s = a.get_in<double>("slow_down_speed_m_s", 0.01, 5.0);
  p.approach.turn_gain = a.get<double>("turn_gain");
  p.approach.kick_tolerance_m = a.get<double>("kick_tolerance_m");
  for (const auto& k : root.children("kick")) {
    KickParams kp;
    kp.name = k.attribute("name");
    kp.min_distance_m = k.get<double>("min_distance_m");
    kp.max_distance_m = k.get<double>("max_distance_m");
    kp.ball_forward_m = k.get<double>("ball_forward_m");
    kp.ball_side_m = k.get<double>("ball_side_m");
    if (k.has_attribute("angle_deg")) kp.angle_rad = k.get_in<double>("angle_deg", -45.0, 45.0) * std::numbers::pi / 180.0;
    kp.placement_tolerance_m = k.get_in_or<double>("placement_tolerance_m", 0.0, 0.2, 0.0);
    kp.control = p.control;
    kp.control.gain_per_s = k.get_in_or<double>("gain_per_s", 0.0, 200.0, kp.control.gain_per_s);
    kp.control.lead_s = k.get_in_or<double>("lead_s", 0.0, 0.1, kp.control.lead_s);
    kp.control.feedforward = k.get_in_or<double>("feedforward", 0.0, 1.5, kp.control.feedforward);
    kp.control.max_speed_rad_s =
        k.get_in_or<double>("max_speed_rad_s", 0.0, 10.0, kp.control.max_speed_rad_s);
    kp.motion.name = kp.name;
    kp.motion.frames = read_frames(k);
    for (const auto& f : k.children("foot")) {
      FootFrame ff;
      ff.duration_s = f.get_in<double>("duration_s", 0.0, 10.0);
      ff.sway_m = f.get_in<double>("sway_m", -0.15, 0.15);
      ff.forward_m = f.get_in<double>("forward_m", -0.3, 0.3);
      ff.side_m = f.get_in<double>("side_m", -0.15, 0.3);
      ff.lift_m = f.get_in<double>("lift_m", 0.0, 0.3);
      ff.pitch_rad = f.get_in<double>("pitch_deg", -90.0, 90.0) * std::numbers::pi / 180.0;
      ff.lean_rad = f.get_in<double>("lean_deg", -60.0, 60.0) * std::numbers::pi / 180.0;
      ff.surge_m = f.get_in_or<double>("surge_m", -0.15, 0.15, 0.0);
      kp.foot_frames.push_back(ff);
    }
    p.kicks.push_back(std::move(kp));
  }
  for (const auto& m : root.children("motion")) {
    const std::string name = m.attribute("name");
    KeyframeSequence seq{name, read_frames(m)};
    seq.lie_first = m.get_or<bool>("lie_first", false);
    seq.still_rad_s = m.get_in_or<double>("still_rad_s", 0.05, 5.0, seq.still_rad_s);
    seq.still_cycles = m.get_in_or<int>("still_cycles", 1, 50, seq.still_cycles);
    if (name == "get_up_front") p.get_up_front = std::move(seq);
    else if (name == "get_up_back") p.get_up_back = std::move(seq);
    else m.fail("unknown motion '" + name + "' (get_up_front, get_up_back)");
  }
  if (p.get_up_front.frames.empty() || p.get_up_back.frames.empty())
    root.fail("both get_up_front and get_up_back motions are required");
  return p;
}

}  // namespace

const KickParams& SkillParams::kick_for(double distance_m) const {
  for (const auto& k : kicks)
    if (distance_m >= k.min_distance_m && distance_m <= k.max_distance_m) return k;
  return kicks.back();
}

SkillParams load_skill_params(const std::filesystem::path& file) { return read(core::XmlDocument::load(file, schema())); }

SkillParams parse_skill_params(std::string_view xml, std::string source_name) {
  return read(core::XmlDocument::parse(xml, std::move(source_name), schema()));
}

const SkillParams& default_skill_params(int type) {
  static const std::array<SkillParams, 5> params{
      parse_skill_params(skills_type0_xml(), "skills_type0.xml"), parse_skill_params(skills_type1_xml(), "skills_type1.xml"),
      parse_skill_params(skills_type2_xml(), "skills_type2.xml"), parse_skill_params(skills_type3_xml(), "skills_type3.xml"),
      parse_skill_params(skills_type4_xml(), "skills_type4.xml")};
  if (type < 0 || type > 4) throw std::out_of_range("no skill parameters for type " + std::to_string(type));
  return params[static_cast<std::size_t>(type)];
}

}  // namespace ssl::behaviors
