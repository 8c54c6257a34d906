#pragma once
// What a player tells its teammates in one say (protocol.md 7: at most 20 characters, heard by
// everyone on the field, about one message per team every two cycles): its own pose, whether
// it lies on the ground, the ball as it sees it, the game time of that knowledge, and an
// optional vector of C values in [-1, 1] for a learned communicator (the A3C3 message).
// Positions are in the team-mirrored frame, which speaker and listeners share.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/field/pose2.hpp"

namespace ssl::agent {

// How many communicator values a message carries and on how many bits each: the layout is part
// of a policy (both ends must agree), so it is passed to both encode and decode.
struct CommLayout {
  int values = 0;
  int bits_per_value = 6;
  int bits() const { return values * bits_per_value; }
};

struct TeamMessage {
  int unum = 0;            // 1..11
  double time_s = 0;       // game time the knowledge refers to
  Pose2 pose;              // speaker's own pose
  bool fallen = false;
  std::optional<Eigen::Vector2d> ball;
  std::vector<float> comm;  // layout.values entries in [-1, 1]
};

// Communicator bits left beside the fixed fields.
int max_comm_bits();

// Encodes into at most 20 characters; nullopt if the layout does not fit or unum is not 1..11.
std::optional<std::string> encode_team_message(const TeamMessage& m, const CommLayout& layout);

// Decodes a message heard at game time `heard_at_s` (the stamp is stored modulo 10.24 s and
// placed just before the hearing time). nullopt for text that is not a message of this layout
// (opponents' talk, another version, a corrupt check character).
std::optional<TeamMessage> decode_team_message(std::string_view text, const CommLayout& layout, double heard_at_s);

}  // namespace ssl::agent
