#pragma once
// Who may join which team (protocol.md 3.4; InitEffector and GameStateAspect): team names,
// uniform numbers, hetero robot-type quotas, and the spot each newcomer is placed on.
// A small value; one per server process (team names stick for the life of the process).
#include <Eigen/Core>

#include <array>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "server_bridge/percept/play_mode.hpp"

namespace ssl::standin {

struct RosterQuotas {
  int team_size = 11;
  int max_robot_type_count = 7;   // MaxRobotTypeCount
  int min_robot_types_count = 3;  // MinRobotTypesCount
  int max_sum_two_robot_types = 9;  // MaxSumTwoRobotTypes
  int robot_type_count = 5;       // NAO hetero types 0..4
};

enum class InitRejection {
  kThirdTeam,         // two team names are already known
  kTeamFull,          // 11 players, or no free number for unum 0
  kDuplicateUnum,
  kBadUnum,           // outside 0..11
  kBadRobotType,
  kTypeQuota,         // already 7 of this type
  kTwoTypesQuota,     // two types would exceed 9 together
  kMinimumTypes,      // the roster must still get new types to reach 3
};

struct InitResult {
  std::optional<InitRejection> rejection;  // nullopt: joined
  server_bridge::Side side = server_bridge::Side::kUnknown;
  int unum = 0;
  Eigen::Vector3d torso_m = Eigen::Vector3d::Zero();  // where init puts it
  double yaw_rad = 0;                                 // upright, facing the opponent goal
  bool ok() const { return !rejection; }
};

class TeamRoster {
 public:
  explicit TeamRoster(RosterQuotas quotas = {}, double field_length = 30.0, double field_width = 20.0,
                      double agent_radius = 0.4);

  // (init (unum N)(teamname T)) of an agent whose body is of `robot_type`.
  InitResult init(std::string_view team_name, int unum, int robot_type);

  // A disconnected agent gives its number and its type back (its team name stays known).
  void leave(server_bridge::Side side, int unum, int robot_type);

  std::optional<server_bridge::Side> side_of(std::string_view team_name) const;
  const std::string& team_name(server_bridge::Side side) const { return names_[index(side)]; }

 private:
  static std::size_t index(server_bridge::Side s) { return s == server_bridge::Side::kRight ? 1 : 0; }
  std::optional<InitRejection> check_type(std::size_t team, int type) const;
  Eigen::Vector3d next_slot(std::size_t team);

  RosterQuotas quotas_;
  double field_width_;
  double agent_radius_;
  std::array<std::string, 2> names_;
  std::array<std::set<int>, 2> unums_;
  std::array<std::array<int, 8>, 2> type_counts_{};
  std::array<Eigen::Vector3d, 2> next_init_;
};

}  // namespace ssl::standin
