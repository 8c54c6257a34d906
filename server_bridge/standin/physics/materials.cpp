#include "server_bridge/standin/physics/materials.hpp"

#include <array>

namespace ssl::standin {
namespace {

// Values from protocol.md 13.3; a value whose flag is off is never used.
constexpr std::array<Material, 5> kMaterials{{
    // robot part: soft, slippy, no bounce
    {false, 0.001, 10, true, 0.6, true, 1e-4, true, 0.005},
    // foot and toe (TouchPerceptorHandler): the same surface as a robot part
    {false, 0.001, 10, true, 0.6, true, 1e-4, true, 0.005},
    // ball
    {true, 0.8, 0.8, true, 0.5, true, 0.05, true, 0.6},
    // field: the soft-CFM flag is never switched on, and its slip stays at the default 0.005
    {false, 0, 0, true, 0.2, false, 0.01, true, 0.005},
    // default handler: walls and goal parts
    {true, 0.8, 2.0, false, 0, false, 0, false, 0.005},
}};

void combine(bool a_on, double a, bool b_on, double b, bool& on, double& value) {
  on = a_on || b_on;
  value = a_on && b_on ? (a + b) / 2 : a_on ? a : b_on ? b : 0;
}

}  // namespace

const Material& material(MaterialId id) { return kMaterials[static_cast<std::size_t>(id)]; }

ContactSurface mix(const Material& a, const Material& b) {
  ContactSurface s;
  combine(a.bounce, a.bounce_value, b.bounce, b.bounce_value, s.bounce, s.bounce_value);
  bool unused = false;
  combine(a.bounce, a.bounce_velocity, b.bounce, b.bounce_velocity, unused, s.bounce_velocity);
  combine(a.soft_erp, a.erp, b.soft_erp, b.erp, s.soft_erp, s.erp);
  combine(a.soft_cfm, a.cfm, b.soft_cfm, b.cfm, s.soft_cfm, s.cfm);
  combine(a.slip, a.slip_value, b.slip, b.slip_value, s.slip, s.slip_value);
  return s;
}

}  // namespace ssl::standin
