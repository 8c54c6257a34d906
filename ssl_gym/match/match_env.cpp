#include "ssl_gym/match/match_env.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "agent/decision/observation.hpp"
#include "behaviors/skills/behaviour_registry.hpp"
#include "behaviors/team/decision_clock.hpp"
#include "core/logging/logging.hpp"
#include "server_bridge/net/trainer_command.hpp"
#include "ssl_gym/match/task_formation.hpp"

namespace ssl::gym {

namespace {

constexpr double kCycle_s = 0.02;
constexpr double kTorsoHeight_m = 0.4;
constexpr double kPlacedRobot_m = 0.3;  // a placed robot this close to its spot is where it was put
constexpr double kPlacedBall_m = 0.1;
constexpr std::uint64_t kHealthCheckCycles = 50;
constexpr int kCheckAfterCycles = 3;
constexpr double kUpright = 0.9;  // ground-truth uprightness of a standing robot
constexpr const char* kLearnerTeam = "3dSSL";
constexpr const char* kOpponentTeam = "Scripted";

envs::EnvSpec match_spec(const MatchConfig& c) {
  const int n = c.task.team_size();
  if (n < 1) throw std::invalid_argument("MatchEnv '" + c.task.name + "': no learning player");
  if (auto why = behaviors::DecisionClock{c.min_decision_cycles, c.max_decision_cycles}.invalid()) {
    throw std::invalid_argument("MatchEnv '" + c.task.name + "': " + *why);
  }
  if (c.discount_cycles < 0) {
    throw std::invalid_argument("MatchEnv '" + c.task.name + "': discount_cycles " +
                                std::to_string(c.discount_cycles) + " (0 or more)");
  }
  envs::EnvSpec s;
  s.name = c.task.name;
  s.num_agents = n;
  s.observation_size = agent::kObservationSize;
  // Recorded in the policy file, which ssl-agent --policy checks against its own layout.
  s.observation_version = agent::kObservationVersion;
  s.num_actions = agent::actions_for(n).size();
  s.central_observation_size = 2 * (n + static_cast<int>(c.task.opponents.size()) + 1);
  s.num_senders = n - 1;
  s.reward_kind = envs::RewardKind::kTeam;
  s.max_episode_steps = c.max_episode_steps;
  s.metric_names = match_metric_names();
  return s;
}

enum Metric { kPasses, kBallOut, kOpponentAtBall, kDecisions, kRestarts, kDiscarded, kTime };

}  // namespace

MatchEnv::MatchEnv(MatchConfig config)
    : MultiAgentEnv(match_spec(config)), config_(std::move(config)), judge_(config_.task) {
  const int n = config_.task.team_size();
  actions_ = agent::actions_for(n);
  for (int i = 0; i < n; ++i) keys_.push_back({server_bridge::Side::kLeft, i + 1});
  for (std::size_t k = 0; k < config_.task.opponents.size(); ++k)
    keys_.push_back({server_bridge::Side::kRight, static_cast<int>(k) + 1});
  for (const auto& p : config_.task.learners) formation_.push_back(p.position);
  action_.assign(static_cast<std::size_t>(n), 0);
  decided_at_.assign(static_cast<std::size_t>(n), 0);
  due_.assign(static_cast<std::size_t>(n), 1);
  fresh_.assign(static_cast<std::size_t>(n), 0);
}

MatchEnv::~MatchEnv() {
  session_.reset();
  if (pool_) pool_->stop();
}

std::unique_ptr<envs::MultiAgentEnv> MatchEnv::clone() const { return std::make_unique<MatchEnv>(config_); }

pid_t MatchEnv::server_pid() const { return pool_ ? pool_->pid(0) : -1; }

// The one place where an action index becomes a Decision (agent/decision/soccer_actions.hpp).
agent::Decision MatchEnv::learner_decision(int i, const agent::WorldState& w) {
  if (heuristic_) return heuristic_->decide(w);
  const auto k = static_cast<std::size_t>(i);
  agent::Decision d = agent::decision_for(actions_, action_[k], w, formation_[k]);
  // As PolicyStrategy marks the decisions it makes anew in ssl-agent: the first hand-over of
  // a new action restarts a finished behaviour.
  d.fresh = fresh_[k] != 0;
  fresh_[k] = 0;
  return d;
}

core::Expected<core::Ok, std::string> MatchEnv::connect() {
  if (!pool_) {
    PoolConfig pc;
    pc.size = 1;
    pc.command = config_.server;
    auto pool = ServerPool::start(std::move(pc));
    if (!pool) return core::Unexpected{"server: " + pool.error().message};
    pool_.emplace(std::move(*pool));
  }
  if (session_) return core::Ok{};
  std::vector<RobotSpec> robots;
  for (int i = 0; i < config_.task.team_size(); ++i) {
    robots.push_back({kLearnerTeam, i + 1, config_.robot_type,
                      [this, i](const agent::WorldState& w) { return learner_decision(i, w); }});
  }
  for (std::size_t k = 0; k < config_.task.opponents.size(); ++k) {
    robots.push_back({kOpponentTeam, static_cast<int>(k) + 1, config_.robot_type, config_.task.opponent_decider});
  }
  SessionOptions so;
  so.receive_timeout = config_.receive_timeout;
  auto session = MatchSession::open(pool_->ports(0), std::move(robots), so);
  if (!session) return core::Unexpected{session.error()};
  session_ = std::move(*session);
  // The learners joined first and play left (protocol.md 3); the keys and formation follow
  // the sides the server gave.
  for (int r = 0; r < session_->size(); ++r) keys_[static_cast<std::size_t>(r)].side = session_->side(r);
  for (int i = 0; i < config_.task.team_size(); ++i) {
    formation_[static_cast<std::size_t>(i)] =
        to_team_frame(config_.task.learners[static_cast<std::size_t>(i)], session_->side(i)).position;
  }
  if (config_.heuristic_control) {
    heuristic_.reset();  // it points at the formation about to change
    heuristic_formation_ = task_formation(formation_);
    heuristic_.emplace(heuristic_formation_);
  }
  // From now on the server advances only when our robots answer: only the step watchdog judges it.
  pool_->set_step_driven(0, true);
  return core::Ok{};
}

core::Expected<core::Ok, std::string> MatchEnv::run_cycle(const std::string& trainer) {
  pool_->expect_progress(0, config_.step_timeout);
  auto c = session_->cycle(trainer);
  if (!c) return c;
  pool_->progress_made(0);
  ++episode_cycles_;
  ++total_cycles_;
  // The pool's own monitor connection must be drained too, or the server cuts it off once
  // 8 MB have queued up (pool README, "Health and the watchdog"); a look every second of game
  // time is cheap and catches what the step watchdog would not.
  if (total_cycles_ % kHealthCheckCycles == 0) {
    const ServerStatus& st = pool_->check(0);
    if (st.health != ServerHealth::kHealthy) return core::Unexpected{"health check: " + st.reason};
  }
  update_truth();
  return core::Ok{};
}

void MatchEnv::update_truth() { truth_ = field_truth(session_->monitor().truth(), keys_); }

core::Expected<core::Ok, std::string> MatchEnv::place() {
  namespace tc = server_bridge::trainer;
  const SoccerTask& task = config_.task;
  std::vector<agent::Pose2> spots(task.learners);
  spots.insert(spots.end(), task.opponents.begin(), task.opponents.end());
  std::fill(action_.begin(), action_.end(), 0);  // stand while settling
  std::string misplaced;
  for (int attempt = 0; attempt < config_.placement_attempts; ++attempt) {
    std::string text;
    for (std::size_t r = 0; r < spots.size(); ++r) {
      const auto& p = spots[r];
      text += tc::agent_move(keys_[r].unum, keys_[r].side, {p.position.x(), p.position.y(), kTorsoHeight_m},
                             p.heading_rad);
    }
    text += tc::ball_state({task.ball.x(), task.ball.y(), 0.042}, Eigen::Vector3d::Zero());
    text += tc::play_mode(server_bridge::PlayMode::kPlayOn);
    if (auto c = run_cycle(text); !c) return c;
    for (std::size_t r = 0; config_.notify_moved && r < spots.size(); ++r) {
      session_->player(static_cast<int>(r)).notify_moved(to_team_frame(spots[r], keys_[r].side));
    }
    // Checked as soon as the monitor has shown a step after the move (every other step), not
    // after settling: a robot moved with its joints in a fallen pose may fall over again.
    for (int k = 0; k < kCheckAfterCycles; ++k) {
      if (auto c = run_cycle(); !c) return c;
    }
    misplaced.clear();
    if (!truth_.complete()) misplaced = "no complete ground truth";
    if (misplaced.empty() && (*truth_.ball - task.ball).norm() >= kPlacedBall_m) misplaced = "the ball";
    for (std::size_t r = 0; misplaced.empty() && r < spots.size(); ++r) {
      if ((*truth_.robots[r] - spots[r].position).norm() >= kPlacedRobot_m) misplaced = "robot " + std::to_string(r);
    }
    if (!misplaced.empty()) continue;
    for (int k = kCheckAfterCycles; k < config_.settle_limit_cycles; ++k) {
      if (k >= config_.settle_cycles) {
        bool settled = true;
        for (int i = 0; i < task.team_size(); ++i) settled = settled && session_->player(i).registry().decision_point();
        if (settled) break;
      }
      if (auto c = run_cycle(); !c) return c;
      // The fall detector's filters still remember the robot lying before the move, and a
      // get-up started on that would throw the upright robot over: dropped while it stands.
      for (std::size_t r = 0; config_.notify_moved && r < spots.size(); ++r) {
        auto& player = session_->player(static_cast<int>(r));
        if (player.registry().current() == agent::BehaviourId::kGetUp && truth_.uprightness[r] > kUpright) {
          player.notify_moved(to_team_frame(spots[r], keys_[r].side));
        }
      }
    }
    // A robot that fell over while settling is placed again; after the last attempt it starts
    // lying (get-up is one of its actions): that is no fault of the server.
    bool fell = false;
    for (std::size_t r = 0; r < spots.size(); ++r) fell = fell || truth_.uprightness[r] < kUpright;
    if (!fell || attempt + 1 == config_.placement_attempts) return core::Ok{};
    misplaced = "a robot that fell";
  }
  return core::Unexpected{misplaced + " not where the trainer put it after " +
                          std::to_string(config_.placement_attempts) + " attempts"};
}

core::Expected<core::Ok, std::string> MatchEnv::prepare() {
  if (auto c = connect(); !c) return c;
  return place();
}

void MatchEnv::recover(const std::string& what) {
  auto log = core::logger("ssl_gym");
  const std::string health = pool_ ? std::string(health_name(pool_->check(0).health)) : "not started";
  last_fault_ = what + " (server " + health + ")";
  log->warn("match '{}': {}; restarting the server", config_.task.name, last_fault_);
  ++faults_;
  session_.reset();
  if (pool_) {
    if (auto r = pool_->restart(0); !r) log->error("match '{}': restart failed: {}", config_.task.name, r.error().message);
  }
}

void MatchEnv::on_reset(envs::TimeStep& out) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string failure;
  bool ready = false;
  for (int attempt = 0; attempt < config_.reset_attempts && !ready; ++attempt) {
    episode_cycles_ = 0;
    auto p = prepare();
    if (p) {
      ready = true;
    } else {
      failure = p.error();
      recover("reset: " + failure);
    }
  }
  if (!ready) {
    throw std::runtime_error("MatchEnv '" + config_.task.name + "': no match after " +
                             std::to_string(config_.reset_attempts) + " attempts: " + failure);
  }
  episode_cycles_ = 0;
  judge_.reset();
  judged_update_ = -1;
  std::fill(due_.begin(), due_.end(), std::uint8_t{1});
  std::fill(decided_at_.begin(), decided_at_.end(), 0);
  write(out);
  last_reset_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool MatchEnv::due(int i) const {
  const auto elapsed = static_cast<int>(episode_cycles_ - decided_at_[static_cast<std::size_t>(i)]);
  const behaviors::DecisionClock clock{config_.min_decision_cycles, config_.max_decision_cycles};
  // The heuristic decides inside the player at every decision point; the env's steps only
  // carry the clock, at the longest decision, so that the step cap does not end its episodes
  // before a policy's would.
  if (heuristic_) return clock.expired(elapsed);
  // The rule ssl-agent --policy plays by, so that a policy is asked where it was trained: only
  // where its behaviour can be left (behaviors::Player::think asks its decider nowhere else),
  // and there when the clock says. Asked in the middle of a kick or a get-up, a policy would
  // choose from what it sees before the motion's end, for a decision that starts after it.
  const behaviors::BehaviourRegistry& registry = session_->player(i).registry();
  return registry.decision_point() && clock.due(elapsed, registry.status());
}

void MatchEnv::on_step(std::span<const int> actions, envs::TimeStep& out) {
  const int n = spec().num_agents;
  int deciding = 0;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!due_[k]) continue;
    action_[k] = actions[k];
    decided_at_[k] = episode_cycles_;
    fresh_[k] = 1;
    ++deciding;
  }
  out.metrics(kDecisions) = static_cast<float>(deciding);
  if (!session_) {
    // The match broke at the last reset's end or before; nothing to step.
    out.aborted = true;
    discarded_ += deciding;
    out.metrics(kDiscarded) = static_cast<float>(deciding);
    return;
  }
  float reward = 0;
  bool decide = false;
  const std::uint64_t cycles_before = episode_cycles_;
  while (!decide) {
    if (auto c = run_cycle(); !c) {
      // The transition in flight never completed: no reward, the observations stay those the
      // actions were chosen from (the learner discards it and bootstraps from them).
      const int restarts_before = restarts();
      recover(c.error());
      out.aborted = true;
      discarded_ += deciding;
      out.metrics(kDiscarded) = static_cast<float>(deciding);
      out.metrics(kRestarts) = static_cast<float>(restarts() - restarts_before);
      return;
    }
    // Monitor updates come every other step: judge each once, at its own time. Counted, not
    // told apart by their game time, which stands still when the game is stopped and would
    // stop the judging and the judge's clock (the ball's speed).
    const server_bridge::MonitorState& monitor = session_->monitor();
    if (monitor.updates() != judged_update_) {
      judged_update_ = monitor.updates();
      const CycleOutcome o = judge_.judge(monitor.sim_time_estimate_s(), truth_);
      reward += o.reward;
      out.metrics(kPasses) += static_cast<float>(o.passes);
      if (o.end != TaskEnd::kNone) {
        out.terminated = true;
        out.metrics(o.end == TaskEnd::kBallOut ? kBallOut : kOpponentAtBall) = 1;
        break;
      }
    }
    if (sim_time_s() >= config_.task.time_limit_s) {
      out.truncated = true;
      break;
    }
    for (int i = 0; i < n; ++i) {
      due_[static_cast<std::size_t>(i)] = due(i) ? 1 : 0;
      decide = decide || due_[static_cast<std::size_t>(i)];
    }
  }
  if (out.terminated || out.truncated) std::fill(due_.begin(), due_.end(), std::uint8_t{1});
  const auto cycles = static_cast<double>(episode_cycles_ - cycles_before);
  out.metrics(kTime) = static_cast<float>(cycles * kCycle_s);
  if (config_.discount_cycles > 0) out.duration = static_cast<float>(cycles / config_.discount_cycles);
  out.rewards.setConstant(reward);
  write(out);
}

void MatchEnv::write(envs::TimeStep& out) {
  const int n = spec().num_agents;
  for (int i = 0; i < n; ++i) {
    const agent::Observation o = agent::build_observation(session_->player(i).world());
    out.observations.row(i) = Eigen::Map<const Eigen::RowVectorXf>(o.features.data(), agent::kObservationSize);
    for (int s = 0, j = 0; j < n; ++j) {
      if (j != i) out.delivery(i, s++) = j;
    }
  }
  Eigen::RowVectorXf central(spec().central_observation_size);
  central_features(truth_, n, std::span<float>(central.data(), static_cast<std::size_t>(central.size())));
  out.central_observations.rowwise() = central;
  std::copy(due_.begin(), due_.end(), out.active.begin());
}

}  // namespace ssl::gym
