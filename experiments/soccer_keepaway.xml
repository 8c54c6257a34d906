<?xml version="1.0" encoding="UTF-8"?>
<!-- Keep-Away (envs.md 3.6) on the stand-in: 3 keepers, +1 per completed pass, -10 and the
     end when the scripted taker (from the centre spot) reaches the ball; 100 s of game time or
     500 decision steps. Centralized critic, no messages (C = 0), γ 0.9, 25-step segments as in
     soccer_passing.xml, 40/80/40 networks, lr 1e-3 (the original's several-match runs). γ per
     2 s of game time rather than per step: per step, keepers that only stand (0.2 s steps)
     push the -10 far away in steps and learn nothing else. One worker per match (each starts
     its own server). -->
<experiment name="soccer_keepaway" seed="1">
  <env name="soccer/keepaway">
    <param name="server" value="0"/>
    <param name="seed" value="1"/>
    <param name="time_limit_s" value="100"/>
    <param name="max_episode_steps" value="500"/>
    <param name="max_decision_cycles" value="1000"/>
    <param name="discount_cycles" value="100"/>
    <param name="taker_x" value="0"/>
    <param name="taker_y" value="0"/>
  </env>
  <algorithm name="a3c3" gamma="0.9" learning_rate="1e-3" comm_size="0" n_step="25"
             entropy_coef="0.01" value_coef="0.5" clip_norm="40"
             adam_beta1="0.9" adam_beta2="0.999" adam_epsilon="1e-8"/>
  <network comm_hidden="40" hidden1="80" hidden2="40" activation="relu"/>
  <channel noise="0" delivery_failure="0" jumble="0"/>
  <original credit_map="false" carry_training="false" timeout_terminal="false" pooled_update="false"/>
  <workers count="2" sharing="striped"/>
  <budget env_steps="0" episodes="20000"/>
  <output dir="runs/soccer_keepaway" checkpoint_every="100"/>
</experiment>
