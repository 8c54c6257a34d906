#pragma once
// The soccer referee of rcssserver3d 0.7.3 as a deterministic, physics-free state machine
// (protocol.md 9; GameStateAspect, BallStateAspect and SoccerRuleAspect of the real server).
// Once per cycle, after the physics step, step() reads a RefereeView and returns the ball and
// robot placements the world must apply; the play mode, scores and game time it keeps are what
// the GS perceptor reports.
//
// Fouls (referee_fouls.cpp, referee_contacts.cpp): fallen robots, illegal defence, crowding
// (off by default, as in the real server), touching groups and charging; every robot the
// referee moves goes through the server's safe-reposition search (referee_reposition.cpp).
// The self-collision freeze is its own rule (self_collision.hpp).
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
  // In PlayOn, while `side` may not score yet after its last pass mode: the seconds left of
  // PassModeScoreWaitTime (the monitor's pass_mode_score_wait_left/right).
  std::optional<double> pass_mode_score_wait_s(Side side) const;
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
  struct PlayerFouls {
    int ground = 0;
    int not_standing = 0;
    int standing = 0;
    int inside_own_area = 0;
    int prev_inside_own_area = 0;
    int foul_time = 0;
    FoulType last = FoulType::kNone;
    int time_since_ball_touch = 0;  // cycles (playerTimeSinceLastBallTouch)
    int charging_time = 0;          // cycles since the last charging check (playerChargingTime)
  };
  // What the foul counters' resets leave alone.
  struct PlayerMotion {
    int time_since_moved = 50;  // cycles since the referee last moved it (1 s at start)
    std::array<Eigen::Vector3d, 3> velocities{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  };
  // A left player's contacts with one opponent since the last reset: the mean contact point.
  struct OppCollision {
    int unum = 0;
    Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
    int count = 0;
  };
  // AgentState's touch groups: `group` indexes touch_groups_ (-1: the empty set a robot has
  // before its first reset, which does not even hold the robot itself); `old_size` is the size
  // its group had at the last reset.
  struct TouchState {
    int group = -1;
    int old_size = 0;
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
    const RefereeView* view = nullptr;  // the positions at the start of the cycle
  };

  static std::size_t team(Side s) { return s == Side::kRight ? 1 : 0; }
  Cycle begin(const RefereeView& view) const;
  void set_play_mode(PlayMode m);
  void kick_off(Side side);
  void record_ball(const RefereeView& view);

  // Ball and robot placement (referee_placement.cpp).
  void move_ball(Cycle& c, const Eigen::Vector3d& p);
  // SoccerRuleAspect::MoveAgent: `safe` runs the safe-reposition search, which with
  // `avoid_ball` also keeps the target away from the ball.
  void move_robot(Cycle& c, RobotView& r, const Eigen::Vector3d& torso, bool safe = true, bool avoid_ball = true);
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

  // The safe-reposition search (referee_reposition.cpp).
  Eigen::Vector3d safe_reposition(const Cycle& c, const Eigen::Vector3d& target, Side side, int unum, bool avoid_ball);
  bool adjust_for_penalty_area(const Eigen::Vector2d& agent, Side side, int unum, Eigen::Vector2d& pos) const;
  void sample_positions(const Eigen::Vector2d& agent, Side side, int unum, const Eigen::Vector2d& current,
                        std::vector<Eigen::Vector2d>& candidates) const;

  // Robot contacts, touching groups and charging (referee_contacts.cpp).
  void record_contacts(const RefereeView& view);
  void analyse_charging_fouls(Cycle& c);
  void analyse_touch_groups(Cycle& c, Side side, bool only_newly_joined = true);
  void penalize_touching_foul(Cycle& c, Side side, int unum, const Eigen::Vector3d& group_centre);
  void reset_touch_groups(const Cycle& c);
  TouchState& touch(Side side, int unum) { return touch_[team(side)][static_cast<std::size_t>(unum)]; }
  std::size_t group_size(int group) const { return group < 0 ? 0 : touch_groups_[static_cast<std::size_t>(group)].size(); }

  // Fallen robots, illegal defence, crowding (referee_fouls.cpp).
  void automatic_referee(Cycle& c);
  void reset_fouls();
  void reset_player_fouls(PlayerFouls& f) const;
  void analyse_fouls(Cycle& c, Side side);
  void clear_players_automatic(Cycle& c, Side side);
  PlayerFouls& fouls(Side side, int unum) { return fouls_[team(side)][static_cast<std::size_t>(unum)]; }
  PlayerMotion& motion(Side side, int unum) { return motion_[team(side)][static_cast<std::size_t>(unum)]; }
  void record_velocities(const Cycle& c);
  void rank_ball_distances(Side side);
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
  std::array<std::array<PlayerMotion, 12>, 2> motion_{};
  std::array<int, 2> inside_own_area_{0, 0};
  std::array<int, 2> repos_inside_own_area_{0, 0};  // moved into the own area this cycle
  // Distances to the ball and their ranks among the team's players without a foul
  // (CalculateDistanceArrays; 1000 and rank 1 for absent players).
  std::array<std::array<double, 12>, 2> ball_dist_{};
  std::array<std::array<int, 12>, 2> ball_rank_{};
  std::array<double, 2> closest_ball_dist_{1000.0, 1000.0};
  std::array<std::array<TouchState, 12>, 2> touch_{};
  std::vector<std::vector<Agent>> touch_groups_;
  std::array<std::vector<OppCollision>, 12> opp_collisions_;  // kept on the left player
};

}  // namespace ssl::standin
