config: configs/ci.yaml
seed: 1
algorithm: dqn
steps: 10000
settings:
  learning_starts: 100
  exploration_fraction: 0.1
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.05
  target_update_interval: 1000
  gamma: 0.459
toys: 6
chance: 0.16666666666666666
test_trials: 40
session_steps: 500
rows:
- steps: 300
  events: 5
  sb3_accuracy: 0.175
  project_accuracy: 0.325
- steps: 1000
  events: 20
  sb3_accuracy: 0.175
  project_accuracy: 0.3
- steps: 10000
  events: 195
  sb3_accuracy: 0.175
  project_accuracy: 0.425
train_s: 10.69
wall_s: 15.78
versions:
  stable-baselines3: 2.9.2
  torch: 2.14.1+cu130
  gymnasium: 1.4.0
