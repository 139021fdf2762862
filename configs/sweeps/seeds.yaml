# The whole pipeline over five seeds: a different afternoon, with Nico babbling anew and the
# same five people pointed for (`make seeds`). Points share nothing (every stage reads run.seed).
name: seeds
config: ../default.yaml
seeds: [0, 1, 2, 3, 4]
stages: [babble, train-reach, point, collect-headpose, train-rbfn, evaluate]
metrics:
  - pointing.pointing_error_deg_median
  - headpose.delay_mean_s
  - headpose.delay_sd_s
  - headpose.delay_mean_true_s
  - headpose.delay_sd_true_s
  - headpose.delay_unestimated_rate
  - headpose.headpose_error_deg_rms
  - headpose.headpose_jitter_deg_rms
  - evaluation.same_subject_accuracy
  - evaluation.cross_subject_accuracy
  - evaluation.mixed_accuracy
  - evaluation.mixed_misclassified
  - evaluation.closed_loop_success_rate
  - evaluation.closed_loop_success_rate_mixed_network
