#pragma once
// The centralized critic's input with the original's `critic` option (a3c3.md §1.1): agent i's
// column is its central observation, then the action columns of the other N-1 agents in agent
// order (one-hot current actions while acting, so V is V(s, a_-i)), then its received-message
// vector, then (beyond the original) its own local observation. A pure function of its
// arguments, so that acting and the tests build the same input.
#include <span>

#include "envs/api/time_step.hpp"
#include "learning/a3c3/a3c3_model.hpp"
#include "learning/nn/matrix.hpp"

namespace ssl::learning {

// central: N × central rows (the env's layout); observations: N × observation, read only when
// the model's critic sees the agent's observation; action_columns: |A| × N, read only when it
// sees actions; received: N × S·C, read only when it sees messages. out is resized to
// critic_input_size × N.
void fill_critic_inputs(const A3c3Model& model, const envs::AgentMatrix& central, const envs::AgentMatrix& observations,
                        const Mat<float>& action_columns, const envs::AgentMatrix& received, Mat<float>& out);

// One-hot columns (|A| × N) of the chosen actions.
void one_hot_actions(std::span<const int> actions, int num_actions, Mat<float>& out);

}  // namespace ssl::learning
