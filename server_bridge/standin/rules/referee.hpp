#pragma once
// The soccer referee of rcssserver3d 0.7.3 as a deterministic, physics-free state machine
// (protocol.md 9; GameStateAspect, BallStateAspect and SoccerRuleAspect of the real server).
// Once per cycle, after the physics step, step() reads a RefereeView and returns the ball and
// robot placements the world must apply; the play mode, scores and game time it keeps are what
// the GS perceptor reports.
//
// Not modelled (they need contact details the view does not carry): charging fouls, touching
// groups; and the "safe reposition" search the server runs after a move
// (GetSafeReposition), so robots go exactly to the computed targets. The self-collision freeze
// is its own rule (self_collision.hpp).
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "server_bridge/standin/rules/referee_view.hpp"
#include "server_bridge/standin/rules/rule_params.hpp"

namespace ssl::standin {

// Beaming works only while the game is paused for it (protocol.md 6.3).
constexpr bool beam_allowed(PlayMode m) {
  return m == PlayMode::kBeforeKickOff || m == PlayMode::kGoalLeft || m == PlayMode::kGoalRight;
}

constexpr Side opponent(Side s) {
  return s == Side::kLeft ? Side::kRight : s == Side::kRight ? Side::kLeft : Side::kUnknown;
}

enum class RefereeMode {
  kOn,
  kOff,  // --referee off: game time runs, but the play mode changes only by trainer commands
};

class Referee {
 public:
  explicit Referee(RuleParams params = {}, std::uint64_t seed = 0, RefereeMode mode = RefereeMode::kOn);

  // One cycle, after the physics step. Advances game time by one step (unless the mode stops
  // it), records ball touches, then applies the rules.
  RefereeActions step(const RefereeView& view);

  // A trainer command; takes effect immediately. dropBall needs the current positions.
  RefereeActions apply(const TrainerCommand& command, const RefereeView& view);

  PlayMode play_mode() const { return play_mode_; }
  double game_time_s() const { return time_s_; }
  int half() const { return half_; }
  int score_left() const { return score_[0]; }
  int score_right() const { return score_[1]; }
  bool paused() const { return paused_; }
  double mode_time_s() const;  // time since the last play-mode change (GetModeTime)
  const RuleParams& params() const { return params_; }

 private:
  struct Agent {
    Side side = Side::kUnknown;
    int unum = 0;
    bool operator==(const Agent&) const = default;
  };
  struct Touch {
    Agent agent;
    double time_s = 0;
  };
  enum class Foul : std::uint8_t { kNone, kIllegalDefence, kIncapable };
  struct PlayerFouls {
    int ground = 0;
    int not_standing = 0;
    int standing = 0;
    int inside_own_area = 0;
    int prev_inside_own_area = 0;
    int foul_time = 0;
    Foul last = Foul::kNone;
  };
  struct PassState {
    double last_time_in_pass_mode = -1000;
    bool cleared_to_score = false;
    Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
    int touched_unum = -1;
    bool multiple_touched = false;
    bool ball_left_circle = false;
  };
  // The positions the rules read and move during one update (the server moves bodies
  // immediately, so later rules in the same cycle see the new places).
  struct Cycle {
    Eigen::Vector3d ball;
    Eigen::Vector3d ball_velocity;
    std::vector<RobotView> robots;
    int agent_count = 0;
    Side ball_in_goal_box = Side::kUnknown;
    RefereeActions actions;
  };

  static std::size_t team(Side s) { return s == Side::kRight ? 1 : 0; }
  Cycle begin(const RefereeView& view) const;
  void set_play_mode(PlayMode m);
  void kick_off(Side side);
  void record_ball(const RefereeView& view);

  // Ball and robot placement (referee_placement.cpp).
  void move_ball(Cycle& c, const Eigen::Vector3d& p);
  void move_robot(Cycle& c, RobotView& r, const Eigen::Vector3d& torso);
  void clear_players_circle(Cycle& c, const Eigen::Vector3d& centre, double radius, double min_dist, Side side);
  void clear_players_box(Cycle& c, const Eigen::AlignedBox2d& box, double min_dist, Side side);
  void clear_players_before_kick_off(Cycle& c, Side kicking);
  void repel_players(Cycle& c, const Eigen::Vector3d& centre, double radius, Side side, double pad);
  void repel_players_for_kick(Cycle& c, Side side);
  void drop_ball(Cycle& c, Eigen::Vector3d pos);

  // Play modes (referee.cpp).
  void update(Cycle& c);
  void check_time();
  void update_kick_off_scoring(const Cycle& c);
  void update_before_kick_off(Cycle& c);
  void update_kick_off(Cycle& c, Side side);
  void update_set_piece(Cycle& c, Side side, PlayMode mode);
  void update_goal(Cycle& c);
  void update_play_on(Cycle& c);
  bool check_goal(Cycle& c);
  bool check_ball_left_field(Cycle& c);
  void award_goal_kick(Side side);
  void award_corner_kick(Cycle& c, Side side);
  void award_kick_in(Side side);
  void award_free_kick(Side side, bool indirect);
  void punish_indirect_kick_goal(Cycle& c, Agent taker, Side scored_on_goal);
  void reset_kick_checks();
  void set_kick_taken(const Touch& t, bool indirect);
  std::optional<Touch> last_kick_from_free_kick() const;
  bool check_free_kick_taker_foul();

  // Pass mode (referee_pass_mode.cpp).
  bool can_activate_pass_mode(const Cycle& c, Agent a) const;
  void update_pass_mode(Cycle& c, Side side);
  void update_pass_mode_scoring(const Cycle& c);

  // Fallen robots and illegal defence (referee_fouls.cpp).
  void automatic_referee(Cycle& c);
  void reset_fouls();
  void reset_player_fouls(PlayerFouls& f) const;
  void analyse_fouls(Cycle& c, Side side);
  void clear_players_automatic(Cycle& c, Side side);
  PlayerFouls& fouls(Side side, int unum) { return fouls_[team(side)][static_cast<std::size_t>(unum)]; }
  bool enforceable(Side side, int unum) const;
  const Eigen::AlignedBox2d& own_penalty_area(Side side) const { return side == Side::kLeft ? left_area_ : right_area_; }

  RuleParams params_;
  RefereeMode mode_;
  std::mt19937_64 rng_;
  Eigen::AlignedBox2d left_half_, right_half_, left_area_, right_area_;

  // GameStateAspect.
  PlayMode play_mode_ = PlayMode::kBeforeKickOff;
  double time_s_ = 0;
  double lead_time_s_ = 0;  // mode time in BeforeKickOff
  double fup_time_s_ = 0;   // mode time in GameOver
  double last_mode_change_s_ = 0;
  int half_ = 1;
  int last_kick_off_half_ = 0;
  Side next_half_kick_off_ = Side::kUnknown;
  std::array<int, 2> score_{0, 0};
  bool paused_ = true;

  // BallStateAspect.
  std::optional<Touch> last_touch_;
  std::vector<Agent> touching_;
  bool ball_on_field_ = true;
  Eigen::Vector3d last_valid_ball_ = Eigen::Vector3d(0, 0, 0.042);

  // SoccerRuleAspect.
  Eigen::Vector3d free_kick_pos_ = Eigen::Vector3d(0, 0, 0.042);
  bool repel_for_kick_ = false;
  bool allow_kick_off_team_to_score_ = true;
  std::optional<Agent> last_kick_off_taker_;
  bool check_free_kick_taker_foul_ = false;
  bool indirect_kick_ = false;
  double last_free_kick_time_s_ = 0;
  std::optional<Agent> last_free_kick_taker_;
  std::array<PassState, 2> pass_;
  std::array<std::array<PlayerFouls, 12>, 2> fouls_{};
  std::array<int, 2> inside_own_area_{0, 0};
};

}  // namespace ssl::standin
