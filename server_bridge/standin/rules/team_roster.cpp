#include "server_bridge/standin/rules/team_roster.hpp"

#include <algorithm>

#include "server_bridge/standin/rules/beam_rule.hpp"

namespace ssl::standin {

using server_bridge::Side;

TeamRoster::TeamRoster(RosterQuotas quotas, double field_length, double field_width, double agent_radius)
    : quotas_(quotas), field_width_(field_width), agent_radius_(agent_radius) {
  // The first slots sit two agent radii in from the corner of each team's half: (-+14.2, 9.2).
  const double x = field_length / 2 - 2 * agent_radius;
  const double y = field_width / 2 - 2 * agent_radius;
  next_init_ = {Eigen::Vector3d(-x, y, agent_radius), Eigen::Vector3d(x, y, agent_radius)};
}

std::optional<Side> TeamRoster::side_of(std::string_view team_name) const {
  for (std::size_t i = 0; i < 2; ++i) {
    if (!names_[i].empty() && names_[i] == team_name) return i == 0 ? Side::kLeft : Side::kRight;
  }
  return std::nullopt;
}

// GameStateAspect::InsertRobotType, in its order of checks.
std::optional<InitRejection> TeamRoster::check_type(std::size_t team, int type) const {
  const auto& counts = type_counts_[team];
  int robots = 0;
  int types = 0;
  int max_two = 0;
  const auto t = static_cast<std::size_t>(type);
  for (std::size_t j = 0; j < counts.size(); ++j) {
    if (counts[j] > 0) {
      robots += counts[j];
      ++types;
    }
    const int two = counts[t] + 1 + (j != t ? counts[j] : 0);
    max_two = std::max(max_two, two);
  }
  if (counts[t] == quotas_.max_robot_type_count) return InitRejection::kTypeQuota;
  if (max_two > quotas_.max_sum_two_robot_types) return InitRejection::kTwoTypesQuota;
  // Near the end of the roster, only types not used yet may join until there are enough types.
  if (quotas_.team_size - robots <= quotas_.min_robot_types_count - types && counts[t] != 0) {
    return InitRejection::kMinimumTypes;
  }
  return std::nullopt;
}

// RequestInitPosition: each newcomer 3 agent radii (1.2 m) further down the column; past the
// bottom sideline the column restarts at the top, 2 radii further along x.
Eigen::Vector3d TeamRoster::next_slot(std::size_t team) {
  Eigen::Vector3d& next = next_init_[team];
  const Eigen::Vector3d slot = next;
  next.y() -= 3 * agent_radius_;
  if (next.y() < -field_width_ / 2) {
    next.y() = field_width_ / 2 - 2 * agent_radius_;
    next.x() += 2 * agent_radius_;
  }
  return slot;
}

InitResult TeamRoster::init(std::string_view team_name, int unum, int robot_type) {
  InitResult r;
  std::optional<Side> side = side_of(team_name);
  if (!side) {
    // The first team name ever seen plays left, the second right, a third is refused.
    for (std::size_t i = 0; i < 2 && !side; ++i) {
      if (names_[i].empty()) {
        names_[i] = std::string(team_name);
        side = i == 0 ? Side::kLeft : Side::kRight;
      }
    }
  }
  if (!side) {
    r.rejection = InitRejection::kThirdTeam;
    return r;
  }
  const std::size_t t = index(*side);
  if (robot_type < 0 || robot_type >= quotas_.robot_type_count) {
    r.rejection = InitRejection::kBadRobotType;
    return r;
  }
  if (unum < 0 || unum > quotas_.team_size) {
    r.rejection = InitRejection::kBadUnum;
    return r;
  }
  if (unum == 0) {
    for (int n = 1; n <= quotas_.team_size && unum == 0; ++n) {
      if (!unums_[t].contains(n)) unum = n;
    }
  }
  if (unum == 0 || static_cast<int>(unums_[t].size()) >= quotas_.team_size) {
    r.rejection = InitRejection::kTeamFull;
    return r;
  }
  if (unums_[t].contains(unum)) {
    r.rejection = InitRejection::kDuplicateUnum;
    return r;
  }
  if (const auto quota = check_type(t, robot_type)) {
    r.rejection = quota;
    return r;
  }
  unums_[t].insert(unum);
  ++type_counts_[t][static_cast<std::size_t>(robot_type)];
  r.side = *side;
  r.unum = unum;
  r.torso_m = next_slot(t);
  r.yaw_rad = team_yaw_offset_rad(*side);
  return r;
}

void TeamRoster::leave(Side side, int unum, int robot_type) {
  if (side == Side::kUnknown) return;
  const std::size_t t = index(side);
  if (unums_[t].erase(unum) == 0) return;
  auto& count = type_counts_[t][static_cast<std::size_t>(std::clamp(robot_type, 0, 7))];
  if (count > 0) --count;
}

}  // namespace ssl::standin
