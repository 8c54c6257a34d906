<?xml version="1.0" encoding="UTF-8"?>
<!-- Pursuit (envs.md 3.3) with the original's LocalThreads values (a3c3.md §4): 4 predators,
     γ 0.95, lr 5e-5, 40/80/40 networks, C = 10 (S = 3), episodes capped at 500 steps. -->
<experiment name="poc_pursuit" seed="1">
  <env name="poc/pursuit">
    <param name="grid_size" value="17"/>
    <param name="num_predators" value="4"/>
    <param name="num_prey" value="4"/>
    <param name="window" value="5"/>
    <param name="max_episode_steps" value="500"/>
  </env>
  <algorithm name="a3c3" gamma="0.95" learning_rate="5e-5" comm_size="10" n_step="25"
             entropy_coef="0.01" value_coef="0.5" clip_norm="40"
             adam_beta1="0.9" adam_beta2="0.999" adam_epsilon="1e-8"/>
  <network comm_hidden="40" hidden1="80" hidden2="40" activation="relu"/>
  <channel noise="0" delivery_failure="0" jumble="0"/>
  <original credit_map="false" carry_training="false" timeout_terminal="false" pooled_update="false"/>
  <workers count="1" sharing="striped"/>
  <budget env_steps="0" episodes="500000"/>
  <output dir="runs/poc_pursuit" checkpoint_every="500"/>
</experiment>
