#pragma once
// Head scanning for localization: the neck sweeps left and right at a fixed pitch so that flags,
// goal posts and lines keep entering the 120-degree view (protocol.md 5.1), and looks at the
// ball when it was seen recently and is close.
#include "behaviors/skills/behaviour.hpp"

namespace ssl::behaviors {

class HeadScan {
 public:
  // Neck targets for this cycle.
  void step(const SkillContext& ctx, JointTargets& targets);

 private:
  double time_s_ = 0;
};

}  // namespace ssl::behaviors
