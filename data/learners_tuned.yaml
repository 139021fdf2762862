# The winners of `jattn tune-learners` (runs/default/learners_tuning.yaml), written by `make tune-learners`
# (python -m jattn.make.tuned): rerun the search instead of editing. configs/default.yaml extends
# this file; learners.<name> in a config overrides a winner key by key (docs/learners.md, Tuning).
# Trials per learner (4 seeds each): active 33, passive 33, reinforcement 33, bandit 33.
tuned:
  tuning: bc1936b8782f8eb09a6ca85f529db25453f24938993d111edff9e8253bf51506
  world: cccc0e228a81fb346358918237dce494824f208314c5b8377ef23c151c1f9004
  active: {spread_scale: 13.5, goal_scale: 0.0419}
  passive: {updates_per_block: 25, replay_capacity: 4286, replay_batch: 12, learning_rate: 0.0558, rate_decay_updates: 26900.0,
    hidden_units: 37, initial_weight_scale: 0.304, input_gain: 5.94, capture_deg: 22.9, gate_midpoint_events: 30700.0,
    gate_width_events: 1250.0}
  reinforcement: {learning_rate: 0.0111, rate_decay_visits: 13500.0, temperature: 0.0614, discount: 0.614,
    initial_q: 0.165, yaw_bins: 7, pitch_bins: 12, pose_margin_deg: 3.28}
  bandit: {exploration: 1.29, ridge: 0.652, yaw_bins: 11, pitch_bins: 17, pose_margin_deg: 15.0}
