<?xml version="1.0" encoding="UTF-8"?>
<!-- Traffic (envs.md 3.4) with the original's values (a3c3.md §4): 40 cars, γ 0.01, lr 1e-4,
     40/80/40 networks, C = 5 from the neighbours before/after/crossing (S = 3), 3 workers,
     2 000 chief-worker episodes, i.e. about 6 000 in total. -->
<experiment name="poc_traffic" seed="1">
  <env name="poc/traffic">
    <param name="num_cars" value="40"/>
    <param name="intersections" value="6"/>
    <param name="max_episode_steps" value="500"/>
    <param name="original_central_state" value="false"/>
  </env>
  <algorithm name="a3c3" gamma="0.01" learning_rate="1e-4" comm_size="5" n_step="25"
             entropy_coef="0.01" value_coef="0.5" clip_norm="40"
             adam_beta1="0.9" adam_beta2="0.999" adam_epsilon="1e-8"/>
  <network comm_hidden="40" hidden1="80" hidden2="40" activation="relu"/>
  <channel noise="0" delivery_failure="0" jumble="0"/>
  <original credit_map="false" carry_training="false" timeout_terminal="false" pooled_update="false"/>
  <workers count="3" sharing="striped"/>
  <budget env_steps="0" episodes="6000"/>
  <output dir="runs/poc_traffic" checkpoint_every="500"/>
</experiment>
