#pragma once
// Say/hear routing (protocol.md 7; SayEffector, SoccerRuleAspect::Broadcast, AgentState and
// HearPerceptor of the real server): who hears which (say ...) in a cycle, with what direction,
// and the per-listener hearing capacity that lets a player hear about one teammate message and
// one opponent message every 2 cycles.
#include <Eigen/Core>

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "server_bridge/percept/percept.hpp"
#include "server_bridge/percept/play_mode.hpp"

namespace ssl::standin {

// One connected agent as the router sees it in one cycle.
struct HearingAgent {
  server_bridge::Side side = server_bridge::Side::kUnknown;  // kUnknown: not yet in a team; neither says nor hears
  int unum = 0;
  std::string team_name;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // world, torso
};

struct SayCommand {
  server_bridge::Side side = server_bridge::Side::kUnknown;
  int unum = 0;
  std::string text;
};

enum class SayVerdict { kAccepted, kTooLong, kIllegalCharacter, kUnknownSpeaker };

// mSayMsgSize 20; characters 0x20..0x7E except space and parentheses.
SayVerdict check_say_text(std::string_view text);

struct HearingParams {
  int hear_max = 2;    // AgentState mHearMax
  int hear_inc = 1;    // regained per cycle (per perception)
  int hear_decay = 2;  // spent per accepted message
  double audio_cut_distance_m = 50.0;  // mAudioCutDist
};

class HearingRouter {
 public:
  explicit HearingRouter(HearingParams params = {}) : params_(params) {}

  struct Step {
    // Parallel to the agents passed in: what each hears this cycle, in the server's order
    // (its own message as self, then a teammate's, then an opponent's).
    std::vector<std::vector<server_bridge::HeardMessage>> heard;
    std::vector<SayVerdict> verdicts;  // parallel to the say commands
  };

  // One cycle: the says in the order the server realises them (they arrive at the start of the
  // cycle), then every agent's hear perception with the game time at perception time.
  // A say with an illegal character is logged, as the server does; a too-long one silently dropped.
  Step step(std::span<const HearingAgent> agents, std::span<const SayCommand> says, double game_time_s);

  // Forget a disconnected agent's capacity (a new agent with its number starts fresh).
  void remove(server_bridge::Side side, int unum) { state_.erase({side, unum}); }

 private:
  struct Pending {
    bool present = false;
    std::string team;
    double direction_rad = 0;
    std::string text;
  };
  struct ListenerState {
    int mate_capacity = 2;
    int opponent_capacity = 2;
    Pending self, mate, opponent;
  };
  ListenerState& listener(server_bridge::Side side, int unum);

  HearingParams params_;
  std::map<std::pair<server_bridge::Side, int>, ListenerState> state_;
};

}  // namespace ssl::standin
