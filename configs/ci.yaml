# CI configuration: the default experiment with reduced sizes, on the same code paths.
extends: default.yaml

run:
  name: ci

babble:
  samples: 40

forward_model:
  rbf_widths: [1.8, 2.5]
  rbf_ridges: [1.0e-10, 1.0e-8]
  mlp_hidden: [16]
  mlp_l2: [1.0e-4]
  mlp_restarts: 1
  fresh_poses: 40
  jacobian_poses: 5

point:
  reachable_targets: 3
  far_targets: 2

curve:
  budgets: [10, 20]
  seeds: 1
  reach_targets: 2

collect:
  samples_per_subject: 10    # the smallest own set the 8/2 split and 5-fold CV below can use
  mixed_test_samples: 10
  calibration_frames: 200    # statistical perception (compare-learners)

rbfn:
  spreads: [0.05, 0.2, 0.8]
  goals: [0.0, 1.0e-3]
  mixed_train_samples: 10

evaluate:
  same_subject_train: 8
  same_subject_test: 2
  repeats: 2
  knn_neighbours: [1, 3]
  svc_c: [10.0]
  svc_gamma: [100.0]
  logistic_c: [10.0]
  bayes_draws: 20
  bayes_test_poses: 60
  closed_loop_trials: 2

learners:
  seeds: [0, 1]
  caregivers: 2
  test_trials_per_subject: 20
  active_checkpoints: [5, 10]
  active_same_checkpoints: [3, 5]
  passive_checkpoints: [100, 300]
  passive_same_checkpoints: [100, 200]
  reinforcement_checkpoints: [300, 1000]
  reinforcement_same_checkpoints: [300, 500]
  reinforcement_session_steps: 500

tuning:
  seeds: [1000]
  candidates_per_round: 1
  rounds: 2

active:
  seeds: [0]
  policies: [uniform, margin]
  budget: 12
  checkpoints: [6, 12]
  test_trials_per_subject: 10
  levels_same: [0.4, 0.5]    # below uniform at 12 points at this size (~55-60%)
  levels_mixed: [0.4, 0.5]

render:
  width_px: 320
  height_px: 240
