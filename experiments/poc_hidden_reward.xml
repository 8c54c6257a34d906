<?xml version="1.0" encoding="UTF-8"?>
<!-- Hidden Reward (envs.md 3.1) with the original's values (a3c3.md §4): 4 agents, γ 0.9,
     lr 1e-4, 20/40/20 networks, 3 workers. C = 10 as in the batch runs (the default is 0). -->
<experiment name="poc_hidden_reward" seed="1">
  <env name="poc/hidden_reward">
    <param name="grid_size" value="5"/>
    <param name="num_agents" value="4"/>
    <param name="max_episode_steps" value="500"/>
  </env>
  <algorithm name="a3c3" gamma="0.9" learning_rate="1e-4" comm_size="10" n_step="25"
             entropy_coef="0.01" value_coef="0.5" clip_norm="40"
             adam_beta1="0.9" adam_beta2="0.999" adam_epsilon="1e-8"/>
  <network comm_hidden="20" hidden1="40" hidden2="20" activation="relu"/>
  <channel noise="0" delivery_failure="0" jumble="0"/>
  <original credit_map="false" carry_training="false" timeout_terminal="false" pooled_update="false"/>
  <workers count="3" sharing="striped"/>
  <budget env_steps="0" episodes="600000"/>
  <output dir="runs/poc_hidden_reward" checkpoint_every="1500"/>
</experiment>
