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
  samples_per_subject: 4
  mixed_test_samples: 5

render:
  width_px: 320
  height_px: 240
