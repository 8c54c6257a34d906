#pragma once
// What an environment hands back from reset() and step(): the "data" half, one value per
// worker and env instance, whose buffers are reused from step to step so that the learner's
// millions of steps do not allocate.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace ssl::envs {

// One row per agent (row-major, so an agent's vector is contiguous).
using AgentMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Row i lists, slot by slot, which agent's message receiver i gets; kNoSender leaves that
// slot zero (a3c3.md 1.2, step 5).
using DeliveryMap = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
inline constexpr int kNoSender = -1;

struct TimeStep {
  AgentMatrix observations;          // N x observation_size
  AgentMatrix central_observations;  // N x central_observation_size
  Eigen::VectorXf rewards;           // N; for RewardKind::kTeam every entry is the team reward
  // What this step adds to the logged episode return: the sum of the per-agent rewards, or
  // the team reward once (a3c3.md 1.3).
  float team_reward = 0.0F;
  // Kept apart as Gymnasium does (a3c3.md, Decision 3): terminated is the task's own end,
  // truncated is the step cap of EnvSpec::max_episode_steps, or an end the env declares that
  // is not the task's (a time limit of its own, a fault).
  bool terminated = false;
  bool truncated = false;
  // The step did not complete (a crashed or hung simulator): truncated is set too, the
  // observations are those the actions were chosen from, and the transition in flight is to be
  // discarded rather than trained on.
  bool aborted = false;
  // N: 1 where the agent decides at this step, 0 where it is still carrying out an earlier
  // decision (asynchronous decisions, envs.md 3.6): its action at the next step is ignored and
  // its reward of this step belongs to its last decision (Decision 24). All 1 unless the env
  // says otherwise.
  std::vector<std::uint8_t> active;
  // Who receives whose message at the next step; it routes the messages passed to the step
  // that produced it (sent at t, received at t+1).
  DeliveryMap delivery;  // N x S
  // The messages each agent receives at the next step, slot k in columns [k*C, (k+1)*C),
  // zeros where the delivery map has kNoSender. All zeros after reset (a3c3.md 1.2).
  AgentMatrix received_messages;  // N x (S*C)
  // This step's value of each counter named in EnvSpec::metric_names.
  Eigen::VectorXf metrics;
  // How long the step lasted, in the env's units of discounting: the learner discounts by
  // γ^duration from this step to the next (semi-Markov discounting, Decision 24), so that in an
  // env whose steps differ in length (asynchronous decisions) a run of short steps does not
  // push a reward or a penalty further into the future than the same time in one long step.
  // 1 (once per step) unless the env says otherwise.
  float duration = 1.0F;
  // Steps taken in this episode so far (0 after reset).
  int step_index = 0;

  bool done() const { return terminated || truncated; }
};

}  // namespace ssl::envs
