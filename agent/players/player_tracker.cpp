#include "agent/players/player_tracker.hpp"

#include <algorithm>

namespace ssl::agent {

namespace {

constexpr double kOwnBodyReach_m = 0.5;

}  // namespace

void PlayerTracker::observe(const server_bridge::VisionPercept& vision, const ViewGeometry& view, const Pose2& self,
                            double torso_height_m, const std::string& own_team, int own_unum, double time_s) {
  for (const auto& p : vision.players) {
    if (!p.unum || *p.unum < 1 || *p.unum > kTeamSize) continue;
    const bool teammate = p.team == own_team;
    if (teammate && *p.unum == own_unum) continue;
    // Before the GS with our unum arrives, our own arms and feet (all within half a metre of the
    // camera) would pass for a teammate.
    if (teammate && own_unum == 0) {
      double farthest = 0;
      for (const auto& part : p.parts) {
        if (part) farthest = std::max(farthest, part->distance_m);
      }
      if (farthest < kOwnBodyReach_m) continue;
    }
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int parts = 0;
    for (const auto& part : p.parts) {
      if (!part) continue;
      sum += view.egocentric(*part).head<2>();
      ++parts;
    }
    if (parts == 0) continue;
    PlayerEstimate& e = (teammate ? teammates_ : opponents_)[static_cast<std::size_t>(*p.unum - 1)];
    e.position = self.to_field(sum / parts);
    e.last_update_s = time_s;
    e.seen = true;
    const auto& head = p.parts[static_cast<std::size_t>(server_bridge::SeenPart::kHead)];
    if (head) e.fallen = view.egocentric(*head).z() + torso_height_m < params_.fallen_head_height_m;
  }
}

void PlayerTracker::hear(const TeamMessage& m) {
  if (m.unum < 1 || m.unum > kTeamSize) return;
  PlayerEstimate& e = teammates_[static_cast<std::size_t>(m.unum - 1)];
  if (e.known() && e.last_update_s > m.time_s) return;
  e.position = m.pose.position;
  e.last_update_s = m.time_s;
  e.seen = false;
  e.fallen = m.fallen;
}

}  // namespace ssl::agent
