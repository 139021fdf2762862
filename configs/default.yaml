# jattn default configuration: the experiment of Doniec, Sun & Scassellati (2006).
# Units: SI (m, rad, s) unless a key says _deg / _px. Robot frame (docs/design.md §3): origin at the
# left camera, X toward the right camera, Y down, Z forward toward the caregiver.

# The learners' tuned constants (the tuned: section): written by `make tune-learners`, never by
# hand.
extends: ../data/learners_tuned.yaml

run:
  name: default
  seed: 7

world:
  # Nico babbles, reaches and points with its right arm (Fig. 2 shows a one-armed point).
  arm: right
  camera:
    # Peripheral cameras. The paper calls its cameras low resolution without numbers;
    # 320x240 is the usual resolution of that era's miniature CCD boards at 10 fps.
    width_px: 320
    height_px: 240
    # Wide-angle peripheral lens (the paper does not give it); 75 deg vertical is ~91 deg
    # horizontal at 4:3, enough to see the table's front row and the hand while looking down.
    vfov_deg: 75.0
    near_m: 0.02   # closer than this is inside Nico's own eyeball and head
    far_m: 3.0
    # The sensor (world/sensor.py): a single-chip colour CCD of that kind under indoor light,
    # 8-bit output. Noise per pixel and channel, drawn afresh each frame: shot noise (variance
    # proportional to the signal) plus read noise, the standard CCD model (Healey & Kondepudy
    # 1994, IEEE PAMI 16(3)); 0.03 DN^2 per DN and 1 DN give an sd of 2.2 DN at mid-grey and
    # 2.9 DN at white, inside the noise levels measured on consumer CCD cameras (about 0.5-4%
    # of the range at mid-grey: Liu, Szeliski, Kang, Zitnick & Freeman 2008, IEEE PAMI 30(2)).
    # Blur: a single-chip camera interpolates each pixel's missing colours from its neighbours
    # in the Bayer mosaic; bilinear demosaicing of red and blue is a [1/4, 1/2, 1/4] kernel per
    # axis, sd 0.71 px -- hence 0.7 px (the lens adds little at 320x240). Without the blur the
    # renderer's edges are hard and noise cannot move a marker's centroid at all (measured:
    # the same pose, the same pose estimate, at any noise). noise: 0 switches the sensor off,
    # blur included: the renderer's pixels as they are.
    noise: 1.0
    read_noise_dn: 1.0
    shot_noise_dn2_per_dn: 0.03
    blur_px: 0.7
  table:
    # An infant seated at a tray: eyes ~25 cm above the table top, which is then ~14 cm
    # below the shoulders, about elbow height for a hanging 14.7 cm upper arm (Snyder 1977).
    top_y_m: 0.25
    near_edge_z_m: 0.12
    depth_m: 0.85
    width_m: 1.0
    rgb: [0.55, 0.50, 0.45]   # unsaturated, so it never passes for a toy
  # The six toys of Fig. 2, read as in docs/design.md §4: front row z = 0.35 m, middle z = 0.55 m,
  # back z = 0.75 m; neighbours 250 mm apart (paper IV-B), all at the same Y (on the table).
  # Each toy is a ball of a distinct saturated hue (>= 15 OpenCV hue units from any other
  # colour in the scene) so that colour segmentation tells them apart; radius 4 cm is the
  # size of a small stuffed animal's body.
  toys:
    LL: {animal: lion,   x_m: -0.25,  z_m: 0.35, rgb: [1.0, 0.5, 0.0]}
    M:  {animal: pig,    x_m: 0.0,    z_m: 0.35, rgb: [1.0, 0.0, 0.6]}
    RR: {animal: genie,  x_m: 0.25,   z_m: 0.35, rgb: [0.1, 0.3, 1.0]}
    L:  {animal: cow,    x_m: -0.125, z_m: 0.55, rgb: [0.2, 0.8, 0.2]}
    R:  {animal: dog,    x_m: 0.125,  z_m: 0.55, rgb: [0.85, 0.1, 0.1]}
    B:  {animal: rabbit, x_m: 0.0,    z_m: 0.75, rgb: [0.0, 0.8, 0.8]}
  hand_marker:
    # A fist in a coloured mitten: radius ~ half the 4.5-5 cm hand breadth of 1-year-olds.
    radius_m: 0.025
    right_rgb: [1.0, 1.0, 0.0]
    left_rgb: [0.55, 0.0, 1.0]

babble:
  samples: 120                 # the paper's babbling budget (III-A, V)
  max_attempts_per_sample: 50  # hand-unseen or colliding configurations redrawn at most this often
  # A share of the poses stretch the arm: the elbow drawn within extended_elbow_deg of straight
  # (the other joints as below). Infants reach for what they see, also for what is out of
  # reach -- the premise of imperative pointing (paper III-A) -- so a stretched arm is a
  # regular part of their motor experience; joint-uniform draws alone give it 15/110 = 14% of
  # the poses, and pointing, which ends there, then rests on extrapolation. 0.25 was
  # chosen from {0, 0.25, 0.4} by benchmarks/bench_pointing_seeds.py on seeds 100-109, which
  # are not the seeds docs/measurements.md reports.
  extended_share: 0.25
  extended_elbow_deg: 15.0
  gaze:
    # Nico first looks at the space in front of its right shoulder (yaw to the right, looking
    # down); of the poses below that do not collide, ~40% keep the whole mitten in both eyes'
    # view from here (measured over 150 poses).
    neck_yaw_deg: -25.0
    neck_pitch_deg: 10.0
    eye_pitch_deg: 10.0
  # Where Nico looks for its hand, in turn, when the first look does not find it: ahead and
  # down at the table, to its left (across the body), up, and down into its lap. From the
  # first look alone 43% of collision-free poses show the hand (31% of those across the body,
  # abduction < -20 deg); with these, 72% (86%) -- measured over 250 poses. A pose that no
  # look finds is redrawn, so without the search babbling would leave out whole regions of
  # the arm's range that pointing needs.
  search_gazes:
    - {neck_yaw_deg: 0.0, neck_pitch_deg: 25.0, eye_pitch_deg: 10.0}
    - {neck_yaw_deg: 25.0, neck_pitch_deg: 20.0, eye_pitch_deg: 10.0}
    - {neck_yaw_deg: -20.0, neck_pitch_deg: -15.0, eye_pitch_deg: 0.0}
    - {neck_yaw_deg: -10.0, neck_pitch_deg: 40.0, eye_pitch_deg: 15.0}
  # Babbling ranges (deg), inside the joint limits: infants' spontaneous arm movements stay
  # mostly in front of the body (von Hofsten 1991); beyond ~95 deg flexion or ~110 deg elbow
  # flexion the hand leaves the eyes' view (above the head, or against the face).
  joint_ranges:
    shoulder_flexion_deg: [0.0, 95.0]
    shoulder_abduction_deg: [-45.0, 50.0]
    humeral_rotation_deg: [-40.0, 60.0]
    elbow_flexion_deg: [0.0, 110.0]
    wrist_flexion_deg: [-60.0, 60.0]
    wrist_deviation_deg: [-20.0, 25.0]

forward_model:
  # train-reach: the candidates, chosen between by 5-fold cross-validation on the babbled
  # (perceived) hand positions. Widths are in joint-range units (each joint scaled to [-1, 1]).
  # Families: rbf (one width for all joints, from the grid below), rbf_ard (one width per
  # joint, set with the ridge by the marginal likelihood: the GP view of the same network) and
  # mlp. The MLP is left out by default: against the one-width net it won CV on 1-4 seeds in
  # 10 and each time extrapolated wildly where pointing ends (the edge of the babbled range:
  # 100-400 mm off, pointing 50-70 deg wrong) where an RBF net falls back toward the mean
  # away from its data; against rbf_ard it won on none of 10 (measured on seeds 100-109).
  families: [rbf, rbf_ard]
  folds: 5
  # Pointing support: the chosen model refitted without the straightest-elbow edge_share of the
  # babbled poses and tested on them -- Nico's own estimate of its error where pointing ends.
  # Below pointing_min_extended_samples such poses, or above pointing_max_edge_rmse_mm, train-reach
  # warns that the set is too poor to point from. Calibrated with bench_pointing_seeds.py on
  # 30-, 60- and 120-sample sets (seeds 0-9, 0-9, 0-29): of the 12 sets above 25 mm, 8 had a
  # toy misread; of the 38 below, 1 (a 60-sample set). 120-sample sets: 7-15 mm.
  edge_share: 0.2
  pointing_min_extended_samples: 10
  pointing_max_edge_rmse_mm: 25.0
  rbf_widths: [0.8, 1.2, 1.8, 2.5, 3.5, 5.0]
  rbf_ridges: [1.0e-12, 1.0e-10, 1.0e-8, 1.0e-6, 1.0e-4]
  mlp_hidden: [16, 32, 64]
  mlp_l2: [1.0e-5, 1.0e-4, 1.0e-3]
  mlp_restarts: 2
  evidence_restarts: 2  # rbf_ard: extra random starts of the marginal-likelihood optimiser
  fresh_poses: 300      # unseen random poses for scoring against the simulator
  jacobian_poses: 50    # poses at which the analytic Jacobian is checked

point:
  controller:
    gain: 0.5                 # alpha in theta <- theta + alpha J# D
    max_step_rad: 0.15        # per 10 Hz tick: 1.5 rad/s
    singular_threshold: 0.02  # m/rad: damping starts below this smallest singular value
    max_damping: 0.05         # m/rad
    max_ticks: 100            # 10 s at the paper's 10 Hz
    tolerance_m: 0.003        # reached
    stall_m: 0.002            # "the arm movement stops": < 2 mm closer over stall_ticks
    stall_ticks: 4
    settle_rad: 0.01          # pointing at rest: shoulder window means move < 0.6 deg
    extension_tolerance_rad: 0.21  # elbow within 12 deg of straight is "extended"
  start_deg: [20.0, 10.0, 0.0, 60.0, 0.0, 0.0]  # arm resting, bent, in front of the body
  eye_pitch_deg: 10.0         # eyes pitched down while the neck foveates the target
  table_gaze: {neck_pitch_deg: 30.0}  # the first look at the table, to find the toys
  reachable_targets: 30
  far_targets: 20
  far_distance_m: [0.45, 0.9]  # from the shoulder; the arm reaches ~0.3 m
  ik_iterations: 200           # the PyBullet IK peer

curve:
  budgets: [15, 30, 60, 120, 240, 480]
  family: rbf_ard   # fitted by the evidence at each budget (rbf: the width/ridge grid, by CV)
  seeds: 3
  reach_targets: 10

caregiver:
  # An adult seated across the table (docs/design.md §4): head ~1 m along Z, above Nico's eye level.
  head_centre_m: [0.02, -0.22, 1.05]
  # The person reads Nico's point as a direction (the toy nearest in angle to the
  # shoulder->hand ray); a second toy within 3 deg of as near is a coin flip -- observers'
  # bias in reading pointing (Bangerter & Oppenheimer 2006, Gesture 6(1): ~3 deg).
  ambiguity_deg: 3.0
  # Head turns: minimum-jerk movements on the head main sequence -- duration growing about
  # linearly with amplitude, 20-40 deg turns lasting ~0.35-0.5 s and peaking at ~100-200 deg/s
  # (Zangemeister, Jones & Stark 1981, Exp. Neurol. 71; Guitton & Volle 1987, J. Neurophysiol.
  # 58; a line through their ranges, not a fit to their data) with ~15% spread between movements.
  turn_base_s: 0.22
  turn_s_per_deg: 0.007
  turn_spread: 0.15
  min_latency_s: 0.2     # the fastest head response to a visual cue (simple reaction time)
  # P starts with the arm: half of the head's turn this long after the arm starts, the rest
  # after the arm stops (Fig. 4b).
  follow_onset_s: 0.5
  follow_share: 0.5
  # Postural sway of her head on top of every movement (world/sway.py): an Ornstein-Uhlenbeck
  # process per axis (yaw, pitch). Time constant: postural sway wanders like a random walk over
  # spans under about a second and is pulled back over longer ones (Collins & De Luca 1993,
  # Exp. Brain Res. 95: the crossover near 1 s, in standing sway). Size: seated people asked to
  # hold their heads still do not (Skavenski, Hansen, Steinman & Winterson 1979, Vision Res.
  # 19); a caregiver who is not asked to moves more. 0.5 deg sd per axis is our reading, not a
  # measurement (sway 0: a head perfectly still between movements).
  sway_sd_deg: 0.5
  sway_time_constant_s: 1.0
  # The paper's five subjects (Fig. 4's M, P, L and two more). Latency: after the arm starts
  # (M) or stops (P's second step, L). Set so that the paper's delay (the arm's stop -> the
  # middle of the dwell; world/subjects.py) pools over the five to Fig. 5 (mean 2.08 s, sd
  # 0.67 s); the split between and within subjects is our assumption. M looks long, L looks
  # back quickly (IV-A). head_share: the head's part of each gaze shift, from head movers
  # (~0.85) to non-movers (~0.35) (Fuller 1992; Goossens & Van Opstal 1997); seats differ by
  # a few cm.
  subjects:
    M: {style: M, latency_mean_s: 1.6, latency_sd_s: 0.4, head_share: 0.85, dwell_s: 3.0,
        seat_offset_m: [0.03, 0.02, 0.0]}
    P: {style: P, latency_mean_s: 0.9, latency_sd_s: 0.5, head_share: 0.6, dwell_s: 2.0,
        seat_offset_m: [-0.04, -0.03, 0.05]}
    L: {style: L, latency_mean_s: 1.9, latency_sd_s: 0.5, head_share: 0.35, dwell_s: 0.9,
        seat_offset_m: [0.0, 0.04, -0.04]}
    A: {style: P, latency_mean_s: 0.7, latency_sd_s: 0.5, head_share: 0.7, dwell_s: 2.2,
        seat_offset_m: [0.05, -0.05, 0.03]}
    S: {style: L, latency_mean_s: 1.2, latency_sd_s: 0.5, head_share: 0.5, dwell_s: 1.2,
        seat_offset_m: [-0.05, 0.0, -0.02]}
  population:
    # Latency by style, set like the five subjects' so that generated people pool to Fig. 5.
    # M, with its long dwell, answers earliest; P and L later (pooled: Fig. 5).
    latency_mean_s: {M: 1.7, P: 1.1, L: 1.6}
    latency_between_sd_s: 0.1
    latency_within_sd_s: 0.3
    head_share_range: [0.3, 0.9]
    dwell_range_s: {M: [2.2, 3.5], P: [1.5, 2.5], L: [0.7, 1.4]}   # M long, L short (IV-A)
    seat_jitter_m: [0.05, 0.04, 0.05]

collect:
  samples_per_subject: 100   # the paper trains on 100 (IV-B): 80/20 within a subject
  mixed_test_samples: 100    # the independent mixed test set of Fig. 7
  extra_subjects: 0
  extraction: fixed          # or "learned": extract at the mean delay estimated from the data
  extraction_delay_s: 2.0    # the paper: "after a 2 s delay"
  start_jitter_deg: 4.0      # the arm does not retract to exactly the same rest every time
  look_at_toy_s: 1.0
  before_point_s: 0.5
  hold_s: 2.0                # "The robot waits for two seconds and then retracts its arm"
  retract_s: 1.0
  after_point_s: 7.0
  box_filter_frames: 20      # the paper's box filter
  # The social-delay estimator's "still" (on the speed of a 5-frame average of the poses) is
  # Nico's: with stillness: learned, its threshold is learned per caregiver from watching her
  # sit still for still_watch_s after it has found her face, before her first point -- the
  # mean of the speed it measures plus rest_speed_sds of its sd (episodes/stillness.py) -- and
  # the dwell is read as a jittery tracker's must be (learning/social_delay.py). A turning head
  # peaks at 50-150 deg/s. stillness: fixed is the estimator for a tracker that does not
  # jitter: the threshold rest_speed_deg_s (8 deg/s: 1 deg per axis of per-frame jitter reads
  # as 3.4 deg/s median, 6.9 at the 95th percentile after that averaging), the longest still run.
  stillness: learned
  still_watch_s: 5.0
  rest_speed_sds: 3.0
  rest_speed_deg_s: 8.0
  # Where Nico first looks for a person: ahead and a little up, across the table (an adult's
  # head is ~1 m away, ~0.2 m above Nico's eyes); it finds the face in its images from there.
  face_search_gaze: {neck_pitch_deg: -10.0}
  # How head poses are perceived: "rendered" (the paper's pipeline: every frame tracked in
  # Nico's images) or "statistical" (each caregiver's tracking rendered at calibration_frames
  # directions, then drawn from the error model fitted to them: perception/tracker_model.py --
  # for large sweeps; validated against rendered: benchmarks/bench_statistical.py).
  perception: rendered
  calibration_frames: 1500     # ~4 s of rendering per caregiver
  calibration_neighbours: 5    # the bias: the mean error of the 5 nearest calibration poses

eyes:
  # Her eyes too (docs/eyes.md): off, the paper's pipeline (head pose only), bit for bit as
  # without this section. On (configs/eyes.yaml, `make eyes`): her eyes drawn (core/eyes.py has
  # their sizes and sources), Nico reads her gaze with its foveal cameras, and evaluate scores
  # every protocol for each network input (head, head+eyes, ray).
  read: false
  fovea:
    # A narrow camera beside each peripheral one. The paper gives no figures for Nico's; 20 deg
    # is of the order of Cog's narrow-angle foveal cameras (Scassellati 1998), 320x240 the
    # peripheral boards'. Her 11.7 mm iris then spans ~7 px at 1.1 m.
    width_px: 320
    height_px: 240
    vfov_deg: 20.0
  calibration_frames: 600   # the statistical mode's gaze-reading model: rendered frames per caregiver
  moved_seat_samples: 0     # per caregiver, after her own and mixed sets: she sits elsewhere
  moved_seat_m: [0.1, 0.3]  # how far (sideways or back): the issue's "allow the users to move freely"

rbfn:
  # The joint-attention network (docs/design.md §6): head pose (unit vector) -> toy position (m).
  # spread: where a unit answers 0.5, in head-pose vector distance (~rad: 0.05 ~ 3 deg,
  # 0.8 ~ 46 deg -- from finer than the tracker to wider than the whole toy layout).
  spreads: [0.02, 0.03, 0.05, 0.08, 0.12, 0.2, 0.3, 0.5, 0.8]
  # goal: training MSE of the position at which growth stops, m^2 (0.01 ~ a 10 cm error,
  # past half the 25 cm toy spacing). Chosen with the spread by 5-fold CV (paper III-B).
  goals: [0.0, 1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2]
  folds: 5
  max_units: 1000            # newrb's default: as many units as samples
  mixed_train_samples: 100   # paper IV-B: 100 samples mixed from the five subjects

evaluate:
  same_subject_train: 80     # paper IV-B: 80 train / 20 test within a subject
  same_subject_test: 20
  repeats: 20                # fresh splits per protocol, for the 95% intervals
  # The scikit-learn peers, each tuned by CV on the same training set as the RBFN.
  peer_folds: 5
  knn_neighbours: [1, 3, 5, 9]
  svc_c: [1.0, 10.0, 100.0]
  svc_gamma: [10.0, 100.0, 1000.0]   # 1/distance^2 in head-pose units: 0.03-0.3
  logistic_c: [1.0, 10.0, 100.0, 1000.0]
  # Bayes bound: the subject model's density of a true head pose given the toy, a kernel
  # density over this many simulated responses per toy and subject (1600 moves it < 1 point:
  # measured); its bandwidth chosen on, and the rule scored on, this many fresh poses each.
  bayes_draws: 400
  bayes_test_poses: 3000
  # Closed loop (paper III-B, end): the caregiver looks at a toy of her choosing; Nico
  # watches until her head settles -- two successive 0.5 s means within 1.5 deg, i.e. turning
  # slower than 3 deg/s (the tracker's error wanders ~0.6 deg per frame while a head turns
  # and stays put while it holds still; measured) -- then selects, foveates and points.
  closed_loop_trials: 100    # per subject
  closed_loop_onset_s: 1.0   # she decides this long after Nico starts watching
  closed_loop_watch_s: 8.0   # Nico gives up after this long
  settle_window_frames: 5
  settle_deg: 1.5
  settle_away_deg: 5.0       # and only once it has turned this far from where it looked before

learners:
  # compare-learners: the paper's active learner against a passive (Nagai et al. 2003) and a
  # reinforcement learner (Triesch et al. 2006) on one statistical world per seed
  # (collect.calibration_frames calibrate its tracker), the same held-out trials for all
  # (docs/learners.md).
  seeds: [0, 1, 2, 3, 4, 5, 6, 7]
  people: population        # each seed draws its own caregivers: intervals over seeds are over people
  caregivers: 5
  test_trials_per_subject: 100
  levels: [0.6, 0.7, 0.8]   # where each seed's curve is read (reached by every learner, and 80%)
  # Budgets: until the curves flatten. The literature's numbers (Nagai: ~2x10^5 events for
  # ~80%; Triesch: 10^4-10^5 steps) lie inside them. mixed: all caregivers' experience
  # together; same: one caregiver's.
  active_checkpoints: [5, 10, 20, 50, 100, 200, 500]      # Nico's points
  active_same_checkpoints: [3, 5, 10, 20, 50, 100]
  passive_checkpoints: [1000, 3000, 10000, 30000, 100000, 300000, 1000000, 3000000]  # her gaze events
  passive_same_checkpoints: [1000, 3000, 10000, 30000, 100000, 300000]
  reinforcement_checkpoints: [1000, 3000, 10000, 30000, 100000, 300000, 1000000]  # 10 Hz time steps
  reinforcement_same_checkpoints: [1000, 3000, 10000, 30000, 100000]
  reinforcement_session_steps: 3000  # 5 min with one caregiver, then the next
  reinforcement_pause_s: 1.0         # she looks at Nico this long between gaze events
  reinforcement_algorithm: sarsa
  # Overrides of the learners' own parameters, key by key (learning/active.py, passive.py,
  # reinforcement.py and bandit.py give each default and whether it is from the source), over
  # the tuning's winners (the tuned: section, from data/learners_tuned.yaml). None here: the race
  # runs with what the search found.
  active: {}
  passive: {}
  reinforcement: {}
  bandit: {}

tuning:
  # tune-learners: the same search for every learner (jattn/race/tuning.py): the module's
  # defaults, then rounds of Sobol candidates, each later round around the best so far.
  seeds: [1000, 1001, 1002, 1003]   # never among learners.seeds (refused); their own people
  candidates_per_round: 16          # per learner, the same for all
  rounds: 2

render:
  # The caregiver's side of the table, above and to Nico's right (the viewpoint of Fig. 2).
  observer_eye_m: [0.35, -0.45, 1.1]
  observer_target_m: [0.0, 0.15, 0.3]
  width_px: 640
  height_px: 480
  # Nico looks down at the table with its arm raised toward the toys.
  gaze: {neck_pitch_deg: 30.0}
  arm_deg: [60.0, 10.0, 0.0, 30.0, 0.0, 0.0]
  # Fig. 2: from Nico's right, at the table, so that the pointing arm is seen side-on.
  fig2_eye_m: [0.9, -0.3, 0.2]
  fig2_target_m: [0.0, 0.15, 0.35]
  # A close view of Nico from in front and to its right, for the model's README.
  preview_eye_m: [0.3, 0.0, 0.6]
  preview_target_m: [0.0, 0.1, 0.05]
  # jattn video: from Nico's right, above the table, Nico and the caregiver both in view.
  video_eye_m: [1.1, -0.45, 0.6]
  video_target_m: [0.0, 0.0, 0.55]
