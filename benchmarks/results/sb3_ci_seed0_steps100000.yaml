config: configs/ci.yaml
seed: 0
algorithm: dqn
steps: 100000
settings:
  learning_starts: 100
  exploration_fraction: 0.1
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.05
  target_update_interval: 10000
  gamma: 0.459
toys: 6
chance: 0.16666666666666666
test_trials: 40
session_steps: 500
rows:
- steps: 300
  events: 5
  sb3_accuracy: 0.075
  project_accuracy: 0.3
- steps: 1000
  events: 18
  sb3_accuracy: 0.125
  project_accuracy: 0.15
- steps: 100000
  events: 1692
  sb3_accuracy: 0.475
  project_accuracy: 0.875
train_s: 118.55
wall_s: 132.94
versions:
  stable-baselines3: 2.9.2
  torch: 2.14.1+cu130
  gymnasium: 1.4.0
