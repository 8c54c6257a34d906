#pragma once
// Everything a match environment is built from (immutable while it runs): the server, the
// task, and the timing of decisions, resets and the watchdog.
#include <chrono>

#include "behaviors/team/decision_clock.hpp"
#include "ssl_gym/match/soccer_task.hpp"
#include "ssl_gym/pool/server_command.hpp"

namespace ssl::gym {

struct MatchConfig {
  // The stand-in in sync mode by default. No referee: the play mode stays PlayOn as the reset
  // sets it, and the environment itself ends an episode whose ball left the field.
  ServerCommand server = [] {
    ServerCommand c;
    c.referee = false;
    c.log_level = "warn";
    return c;
  }();
  SoccerTask task;
  int robot_type = 0;
  // A decision lasts at least min and at most max cycles; in between it ends when the player's
  // behaviour reports done (a kick made, a walk arrived, a get-up finished). The cap is the
  // time limit of the original's asynchronous decisions, so that a long walk is re-decided
  // (behaviors/team/decision_clock.hpp says why 20 s).
  int min_decision_cycles = behaviors::DecisionClock{}.min_cycles;
  int max_decision_cycles = behaviors::DecisionClock{}.max_cycles;
  // The learners play the heuristic team (behaviors/team/heuristic_strategy) with the task's
  // formation (task_formation.hpp) and the actions are ignored: the heuristic baseline, scored
  // by the same judge over the same episodes as a policy.
  bool heuristic_control = false;
  // The worker's cap of envs.md 3.6 (500 loop iterations).
  int max_episode_steps = 500;
  // The learner's γ applies once per this many cycles of game time (TimeStep::duration), or
  // once per step when 0 (the original's). Steps last from min to max_decision_cycles, so with
  // once per step a team that keeps deciding on short actions (stand) pushes an end it cannot
  // avoid (Keep-Away's -10) many steps away and learns to do nothing but that.
  int discount_cycles = 0;
  // A reset: robots and ball moved by trainer commands, then this many cycles standing (and
  // more, up to settle_limit_cycles, while a kick in motion finishes).
  int settle_cycles = 10;
  int settle_limit_cycles = 100;
  // Whether a reset tells each learner and opponent where it was put (Player::notify_moved:
  // localization restarts at the spot, the running behaviour is dropped, and so is a get-up
  // started on stale fall filters while settling). An ssl-agent process is never told, so by
  // default training is not either: a player moved standing finds itself again from vision
  // within the settle time, and one moved lying ends up further off when told than when not
  // (bench_relocation; ssl_gym/README.md, "Resets").
  bool notify_moved = false;
  int placement_attempts = 3;
  int reset_attempts = 3;  // each after a server restart
  // The step watchdog (pool.expect_progress) fires before a connection's receive times out,
  // so a hang is reported as one.
  std::chrono::milliseconds step_timeout{1500};
  std::chrono::milliseconds receive_timeout{2000};
};

}  // namespace ssl::gym
