#pragma once
// Where the other players are: teammates and opponents by uniform number, from vision (the
// body parts a See lists, protocol.md 5.1) and, for teammates, from what they say (protocol.md
// 7; only messages labelled with our own team name). The robot's own parts, which the server
// does not hide, are skipped. Everything is in the team field frame.
#include <Eigen/Core>

#include <array>
#include <span>
#include <string>

#include "agent/comm/team_message.hpp"
#include "agent/field/pose2.hpp"
#include "agent/vision/egocentric.hpp"
#include "server_bridge/percept/percept.hpp"

namespace ssl::agent {

inline constexpr int kTeamSize = 11;

struct PlayerEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double last_update_s = -1;  // game time of the information; -1: never known
  bool seen = false;          // the last update came from our own vision (else from a message)
  bool fallen = false;        // head seen low (vision) or reported lying (message)
  bool known() const { return last_update_s >= 0; }
};

struct PlayerTrackerParams {
  double fallen_head_height_m = 0.25;  // head centre lower than this: lying (protocol.md 9)
};

class PlayerTracker {
 public:
  explicit PlayerTracker(PlayerTrackerParams params = {}) : params_(params) {}

  // One See: `own_team` and `own_unum` identify (and skip) our own parts; `torso_height_m` is the
  // torso centre above the ground (from the kinematics), to tell a lying player's head.
  void observe(const server_bridge::VisionPercept& vision, const ViewGeometry& view, const Pose2& self,
               double torso_height_m, const std::string& own_team, int own_unum, double time_s);
  // A decoded teammate message; older news than what is known is ignored.
  void hear(const TeamMessage& m);

  const std::array<PlayerEstimate, kTeamSize>& teammates() const { return teammates_; }
  const std::array<PlayerEstimate, kTeamSize>& opponents() const { return opponents_; }

 private:
  PlayerTrackerParams params_;
  std::array<PlayerEstimate, kTeamSize> teammates_;
  std::array<PlayerEstimate, kTeamSize> opponents_;
};

}  // namespace ssl::agent
