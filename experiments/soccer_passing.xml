<?xml version="1.0" encoding="UTF-8"?>
<!-- Passing (envs.md 3.6) on the stand-in: 3 learners, +1 per completed pass, 100 s of game
     time or 500 decision steps. Soccer ran with the centralized critic and no messages (C = 0),
     γ 0.9, 25-step segments, 40/80/40 networks, and the learning rate of the original's
     several-match runs (1e-3; 1e-4 is its single-match one). One worker per match (each starts
     its own server). -->
<experiment name="soccer_passing" seed="1">
  <env name="soccer/passing">
    <param name="server" value="0"/>
    <param name="seed" value="1"/>
    <param name="time_limit_s" value="100"/>
    <param name="max_episode_steps" value="500"/>
    <param name="max_decision_cycles" value="1000"/>
  </env>
  <algorithm name="a3c3" gamma="0.9" learning_rate="1e-3" comm_size="0" n_step="25"
             entropy_coef="0.01" value_coef="0.5" clip_norm="40"
             adam_beta1="0.9" adam_beta2="0.999" adam_epsilon="1e-8"/>
  <network comm_hidden="40" hidden1="80" hidden2="40" activation="relu"/>
  <channel noise="0" delivery_failure="0" jumble="0"/>
  <original credit_map="false" carry_training="false" timeout_terminal="false" pooled_update="false"/>
  <workers count="2" sharing="striped"/>
  <budget env_steps="0" episodes="20000"/>
  <output dir="runs/soccer_passing" checkpoint_every="100"/>
</experiment>
