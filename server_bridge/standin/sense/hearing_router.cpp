#include "server_bridge/standin/sense/hearing_router.hpp"

#include <cmath>

#include "core/logging/logging.hpp"

namespace ssl::standin {

using server_bridge::Side;

SayVerdict check_say_text(std::string_view text) {
  for (const char c : text) {
    if (c < 0x20 || c > 0x7E || c == ' ' || c == '(' || c == ')') return SayVerdict::kIllegalCharacter;
  }
  // The character check runs in the SayEffector, the length check later in Broadcast.
  if (text.size() > 20) return SayVerdict::kTooLong;
  return SayVerdict::kAccepted;
}

HearingRouter::ListenerState& HearingRouter::listener(Side side, int unum) {
  auto [it, inserted] = state_.try_emplace({side, unum});
  if (inserted) {
    it->second.mate_capacity = params_.hear_max;
    it->second.opponent_capacity = params_.hear_max;
  }
  return it->second;
}

HearingRouter::Step HearingRouter::step(std::span<const HearingAgent> agents, std::span<const SayCommand> says,
                                        double game_time_s) {
  Step out;
  for (const SayCommand& say : says) {
    const HearingAgent* speaker = nullptr;
    for (const HearingAgent& a : agents) {
      if (a.side == say.side && a.unum == say.unum && a.side != Side::kUnknown) speaker = &a;
    }
    SayVerdict verdict = speaker ? check_say_text(say.text) : SayVerdict::kUnknownSpeaker;
    if (verdict == SayVerdict::kIllegalCharacter) {
      core::logger("standin")->error("(SayEffector) found illegal character. Ignoring message [{}] from {} {}",
                                     say.text, speaker->team_name, speaker->unum);
    }
    out.verdicts.push_back(verdict);
    if (verdict != SayVerdict::kAccepted) continue;

    for (const HearingAgent& a : agents) {
      if (a.side == Side::kUnknown) continue;
      ListenerState& s = listener(a.side, a.unum);
      const bool mate = a.side == speaker->side;
      if (mate && a.unum == speaker->unum) {
        s.self = {true, speaker->team_name, 0, say.text};
        continue;
      }
      if ((speaker->position_m - a.position_m).norm() > params_.audio_cut_distance_m) continue;
      int& capacity = mate ? s.mate_capacity : s.opponent_capacity;
      if (capacity < params_.hear_decay) continue;
      capacity -= params_.hear_decay;
      // The direction is taken in the listener's team-mirrored global frame, not relative to its
      // body (FlipView of speaker minus listener).
      Eigen::Vector3d rel = speaker->position_m - a.position_m;
      if (a.side == Side::kRight) rel = Eigen::Vector3d(-rel.x(), -rel.y(), rel.z());
      (mate ? s.mate : s.opponent) = {true, speaker->team_name, std::atan2(rel.y(), rel.x()), say.text};
    }
  }

  out.heard.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const HearingAgent& a = agents[i];
    if (a.side == Side::kUnknown) continue;
    ListenerState& s = listener(a.side, a.unum);
    auto deliver = [&](Pending& p, bool self) {
      if (!p.present) return;
      out.heard[i].push_back({p.team, game_time_s, self, self ? 0.0 : p.direction_rad, p.text});
      p.present = false;
    };
    deliver(s.self, true);
    if (s.mate_capacity < params_.hear_max) s.mate_capacity += params_.hear_inc;
    deliver(s.mate, false);
    if (s.opponent_capacity < params_.hear_max) s.opponent_capacity += params_.hear_inc;
    deliver(s.opponent, false);
  }
  return out;
}

}  // namespace ssl::standin
