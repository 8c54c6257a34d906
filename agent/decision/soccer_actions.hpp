#pragma once
// The discrete action layout of a learning player (the A3C3 paper's 3dSSL, envs.md §3.6): high-
// level behaviours chosen by a policy, each of which takes many cycles to carry out. Layout v1
// for a team of N players:
//   0            stand where it is
//   1            get up (the registry runs it only while down; upright it ends at once)
//   2 .. N       kick to teammate k = 0 .. N-2, teammates in unum order with self skipped (the
//                order of the observation's teammate block): walk to the ball, then kick with
//                the strength for the distance to that teammate
//   N + 1        move to the player's formation position, facing the ball
// A team of 3 gives the 5 actions of the original's soccer scenarios. The mapping is pure and
// knows no scenario, so the match environments and the competition agent share it; a change of
// meaning or order must bump kActionLayoutVersion.
#include <Eigen/Core>

#include <vector>

#include "agent/decision/decision.hpp"
#include "agent/world/world_state.hpp"

namespace ssl::agent {

inline constexpr int kActionLayoutVersion = 1;

enum class SoccerActionKind { kStand, kGetUp, kKickToTeammate, kMoveToFormation };

struct SoccerAction {
  SoccerActionKind kind = SoccerActionKind::kStand;
  int teammate = -1;  // kKickToTeammate: k in 0 .. N-2

  friend bool operator==(const SoccerAction&, const SoccerAction&) = default;
};

struct SoccerActionSet {
  int team_size = 0;
  std::vector<SoccerAction> actions;  // by action index
  int size() const { return static_cast<int>(actions.size()); }
};

// Throws std::invalid_argument unless 1 <= team_size <= kTeamSize.
SoccerActionSet actions_for(int team_size);

// The unum of teammate k (0 .. team_size-2) as seen by the player with `own_unum` (0 before
// the server has given it: the observation then skips slot 1, and so does this).
int teammate_unum(int k, int own_unum);

// Kick strength in [0, 1] for a pass over `distance_m` (full strength from 15 m).
double kick_strength_for(double distance_m);

// What action `index` of `set` means for this player now. A kick to a teammate it has never
// seen nor heard of has no target, so it stands instead. Throws std::out_of_range for an index
// outside the set.
Decision decision_for(const SoccerActionSet& set, int index, const WorldState& w,
                      const Eigen::Vector2d& formation_position);

}  // namespace ssl::agent
