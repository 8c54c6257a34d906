#include "learning/a3c3/critic_input.hpp"

namespace ssl::learning {

void fill_critic_inputs(const A3c3Model& model, const envs::AgentMatrix& central, const envs::AgentMatrix& observations,
                        const Mat<float>& action_columns, const envs::AgentMatrix& received, Mat<float>& out) {
  const auto agents = central.rows();
  const int c = model.env().central_observation;
  const int a = model.env().actions;
  if (out.rows() != model.critic_input_size() || out.cols() != agents) out.resize(model.critic_input_size(), agents);
  for (Eigen::Index i = 0; i < agents; ++i) {
    auto column = out.col(i);
    column.head(c) = central.row(i).transpose();
    Eigen::Index row = c;
    if (model.critic_action_inputs() > 0) {
      for (Eigen::Index j = 0; j < agents; ++j) {
        if (j == i) continue;
        column.segment(row, a) = action_columns.col(j);
        row += a;
      }
    }
    if (model.critic_message_inputs() > 0) {
      column.segment(row, model.critic_message_inputs()) = received.row(i).transpose();
      row += model.critic_message_inputs();
    }
    if (model.critic_observation_inputs() > 0) {
      column.segment(row, model.critic_observation_inputs()) = observations.row(i).transpose();
    }
  }
}

void one_hot_actions(std::span<const int> actions, int num_actions, Mat<float>& out) {
  const auto n = static_cast<Eigen::Index>(actions.size());
  if (out.rows() != num_actions || out.cols() != n) out.resize(num_actions, n);
  out.setZero();
  for (Eigen::Index j = 0; j < n; ++j) out(actions[static_cast<std::size_t>(j)], j) = 1.0f;
}

}  // namespace ssl::learning
