#pragma once
// A soccer match as a multi-agent environment (DESIGN.md, "Data that flows through training";
// envs.md 3.6). One instance is one match on one server of its own pool, in sync mode; its
// learning players and scripted opponents are in-process agents (match_session.hpp).
//
// Decisions are asynchronous: step() hands each learning player whose decision is due its new
// action (agent/decision/soccer_actions.hpp) and runs the match cycle by cycle until at least
// one learning player must decide again (match_config.hpp) or the episode ends. TimeStep::active
// says who decides next; the others' actions are ignored, and the team reward of every step
// goes to all of them, which the learner folds into each player's last decision (Decision 24).
//
// Faults (the server exits or hangs, a connection drops): the episode is truncated and the
// step marked aborted (its transition is discarded), the server is restarted through the pool,
// and the next reset reconnects.
#include <sys/types.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/decision/soccer_actions.hpp"
#include "behaviors/team/formation.hpp"
#include "behaviors/team/heuristic_strategy.hpp"
#include "envs/api/multi_agent_env.hpp"
#include "ssl_gym/match/field_truth.hpp"
#include "ssl_gym/match/match_config.hpp"
#include "ssl_gym/match/match_session.hpp"
#include "ssl_gym/match/task_judge.hpp"
#include "ssl_gym/pool/server_pool.hpp"

namespace ssl::gym {

// The names of TimeStep::metrics of a match environment (per step); time_s is the game time the
// step took, so an episode's sum is its length in game seconds (Keep-Away's time in possession).
inline const std::vector<std::string>& match_metric_names() {
  static const std::vector<std::string> names{"passes", "ball_out", "opponent_at_ball", "decisions", "restarts",
                                              "discarded_transitions", "time_s"};
  return names;
}

class MatchEnv final : public envs::MultiAgentEnv {
 public:
  explicit MatchEnv(MatchConfig config);
  ~MatchEnv() override;
  // A new environment with the same configuration and its own server (started at its first
  // reset, on the thread that uses it: the pool's servers die with the thread that starts them).
  std::unique_ptr<envs::MultiAgentEnv> clone() const override;

  const MatchConfig& config() const { return config_; }
  // Totals over the environment's life.
  int restarts() const { return pool_ ? pool_->restarts() : 0; }
  long discarded_transitions() const { return discarded_; }
  int faults() const { return faults_; }
  const std::string& last_fault() const { return last_fault_; }
  double last_reset_s() const { return last_reset_s_; }
  std::uint64_t cycles() const { return total_cycles_; }
  double sim_time_s() const { return static_cast<double>(episode_cycles_) * 0.02; }

  // For tests and benchmarks: the running server, the match, the ground truth of the last cycle.
  pid_t server_pid() const;
  MatchSession* session() { return session_.get(); }
  const FieldTruth& truth() const { return truth_; }

 private:
  void on_reset(envs::TimeStep& out) override;
  void on_step(std::span<const int> actions, envs::TimeStep& out) override;

  core::Expected<core::Ok, std::string> prepare();
  core::Expected<core::Ok, std::string> connect();
  core::Expected<core::Ok, std::string> place();
  core::Expected<core::Ok, std::string> run_cycle(const std::string& trainer = {});
  void recover(const std::string& what);
  bool due(int i) const;
  void update_truth();
  void write(envs::TimeStep& out);
  agent::Decision learner_decision(int i, const agent::WorldState& w);

  MatchConfig config_;
  agent::SoccerActionSet actions_;
  std::vector<RobotKey> keys_;  // learners, then opponents
  std::vector<Eigen::Vector2d> formation_;  // each learner's spawn point, in its team frame
  behaviors::Formation heuristic_formation_;  // heuristic_control: held by heuristic_
  std::optional<behaviors::HeuristicStrategy> heuristic_;
  TaskJudge judge_;
  std::optional<ServerPool> pool_;
  std::unique_ptr<MatchSession> session_;  // after pool_: closed before the server stops
  std::vector<int> action_;
  std::vector<std::uint64_t> decided_at_;
  std::vector<std::uint8_t> due_;
  std::vector<std::uint8_t> fresh_;  // the action of this learner is new, not yet handed to its player
  FieldTruth truth_;
  long judged_update_ = -1;  // MonitorState::updates() at the last judgement
  std::uint64_t episode_cycles_ = 0;
  std::uint64_t total_cycles_ = 0;
  long discarded_ = 0;
  int faults_ = 0;
  std::string last_fault_;
  double last_reset_s_ = 0;
};

}  // namespace ssl::gym
