#pragma once
// Contact materials of the real server and its rule for mixing two of them into one contact
// (protocol.md 13.3). Nobody sets mu, so friction is unbounded everywhere and tangential give
// comes only from force-dependent slip.
#include <cstdint>

namespace ssl::standin {

enum class MaterialId : std::uint8_t { kRobot, kFoot, kBall, kField, kDefault };

struct Material {
  bool bounce = false;
  double bounce_value = 0;
  double bounce_velocity = 0;
  bool soft_erp = false;
  double erp = 0;
  bool soft_cfm = false;
  double cfm = 0;
  bool slip = false;
  double slip_value = 0;
};

const Material& material(MaterialId id);

// The surface of a contact between two materials, in the same fields: a flag is on if either
// side has it; a value is the mean when both have it, else the one side's.
using ContactSurface = Material;

ContactSurface mix(const Material& a, const Material& b);

}  // namespace ssl::standin
