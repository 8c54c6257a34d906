<?xml version="1.0" encoding="UTF-8"?>
<!-- Navigation (envs.md 3.2) with the original's values (a3c3.md §4): 2 agents, γ 0.9, lr 1e-4,
     40/80/40 networks, C = 10 as in its parameter search (S = 1). The original trains 150 000
     episodes of its chief worker with 3 workers in the batch runs. -->
<experiment name="poc_navigation" seed="1">
  <env name="poc/navigation">
    <param name="grid_size" value="15"/>
    <param name="num_agents" value="2"/>
    <param name="max_episode_steps" value="500"/>
  </env>
  <algorithm name="a3c3" gamma="0.9" learning_rate="1e-4" comm_size="10" n_step="25"
             entropy_coef="0.01" value_coef="0.5" clip_norm="40"
             adam_beta1="0.9" adam_beta2="0.999" adam_epsilon="1e-8"/>
  <network comm_hidden="40" hidden1="80" hidden2="40" activation="relu"/>
  <channel noise="0" delivery_failure="0" jumble="0"/>
  <original credit_map="false" carry_training="false" timeout_terminal="false" pooled_update="false"/>
  <workers count="3" sharing="striped"/>
  <budget env_steps="0" episodes="450000"/>
  <output dir="runs/poc_navigation" checkpoint_every="1500"/>
</experiment>
