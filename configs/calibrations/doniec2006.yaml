# Which world gives the paper's numbers? (`make calibration`; docs/calibration.md)
#
# History matching of the caregiver parameters nobody measured, each within a range that is
# plausible for a stated reason, against the paper's same-subject and mixed accuracies and its
# social delay; cross-subject accuracy and Fig. 7's count are held out and predicted. This is a
# labelled analysis of its own: configs/default.yaml is not moved toward what it finds
# (configs/paper.yaml is the fitted world, for whoever wants it).
name: calibration
fitted_run: paper   # run.name of the fitted world (configs/paper.yaml)
config: ../default.yaml
# The cheap world: her tracking drawn from the tracker model calibrated on her rendered frames
# (validated against rendered at the default world: benchmarks/bench_statistical.py, and here
# again at the fitted world over three seeds, docs/calibration.md), the evaluation at a sweep's
# resolution (5 re-splits, a coarser Bayes reference) and no closed loop (no target reads it).
set:
  - collect.perception=statistical
  - evaluate.repeats=5
  - evaluate.closed_loop_trials=0
  - evaluate.bayes_draws=100
  - evaluate.bayes_test_poses=1000
seeds: [0, 1]        # every design point at each: babbling, the reach model and pointing per seed
waves: [30, 20]      # design points per wave (wave 1: the base world besides)
cutoff: 3.0          # Pukelsheim's three-sigma rule (any unimodal distribution)
candidates: 20000
stages: [babble, train-reach, point, collect-headpose, train-rbfn, evaluate]
parameters:
  # Where each of the five sat, about the common seat: the default offsets (a few cm each, none
  # measured) times this. 0: everyone sat exactly at one marked place; 2: offsets up to ~13 cm,
  # people shifting within a chair and leaning (an adult's seated sway and lean reaches several
  # cm without getting up; the paper says nothing of the seat).
  seat_scale:
    range: [0.0, 2.0]
    scale: caregiver.subjects.*.seat_offset_m
    default: 1.0
    source: no measurement; from one marked seat to twice the default's few-cm offsets
  # How differently the five share a gaze shift between head and eyes: each subject's head share
  # about their mean, times this. 1: the default's 0.35-0.85, from non-movers to head movers
  # (Fuller 1992, Exp. Brain Res. 92; Goossens & Van Opstal 1997, Exp. Brain Res. 114); 0: five
  # people alike. Not above 1: the default already spans the literature's extremes.
  head_share_spread:
    range: [0.0, 1.0]
    spread: caregiver.subjects.*.head_share
    default: 1.0
    source: Fuller 1992 (head movers to non-movers); 0 = five alike
  # The five's mean head share, moved by this from the default's 0.6: 0.45-0.75 keeps every
  # share within [0.2, 1.0] at any spread, inside the range of head contributions to gaze shifts
  # of 20-40 deg (Freedman & Sparks 1997, J. Neurophysiol. 77; Fuller 1992).
  head_share_shift:
    range: [-0.15, 0.15]
    shift: caregiver.subjects.*.head_share
    default: 0.0
    source: Freedman & Sparks 1997; Fuller 1992 (head contribution to 20-40 deg gaze shifts)
  # Her head's postural sway between movements (sd per axis; the default 0.5 deg is our reading
  # of Skavenski et al. 1979, not a measurement): from perfectly still to twice that.
  sway_sd_deg:
    range: [0.0, 1.0]
    key: caregiver.sway_sd_deg
    default: 0.5
    source: our reading of Skavenski et al. 1979 (0.5 deg), from still to twice it
  # How long each subject dwells on the toy before looking back (default 0.9-3.0 s, set from
  # Fig. 4's curves by eye), times this.
  dwell_scale:
    range: [0.5, 2.0]
    scale: caregiver.subjects.*.dwell_s
    default: 1.0
    source: Fig. 4's curves read by eye; half to twice
  # Each subject's mean latency after the arm's cue, moved by this (default 0.7-1.9 s): the
  # shortest stays above the 0.2 s of a simple reaction time (caregiver.min_latency_s).
  latency_shift_s:
    range: [-0.4, 0.4]
    shift: caregiver.subjects.*.latency_mean_s
    default: 0.0
    source: set with the dwell to pool to Fig. 5; +-0.4 s keeps every mean above a reaction time
targets:
  # The paper's numbers with its own sampling error. Same-subject: five subjects' 20 test
  # samples each (IV-B); mixed: one test set of 100 (IV-B); the delay: Fig. 5, whose count the
  # paper does not give -- 500, each subject's 100 points, is our reading.
  evaluation.same_subject_accuracy: {paper: 0.95, error: binomial, count: 100, source: "IV-B: 5 x 20 test samples"}
  evaluation.mixed_accuracy: {paper: 0.85, error: binomial, count: 100, source: "IV-B: 100 test samples"}
  headpose.delay_mean_s: {paper: 2.08, error: mean, sd: 0.67, count: 500, source: Fig. 5}
  headpose.delay_sd_s: {paper: 0.67, error: sd, count: 500, source: Fig. 5}
held_out:
  # Predicted from the worlds the targets leave, never fitted.
  evaluation.cross_subject_accuracy: {paper: 0.62, error: binomial, count: 100, source: "IV-B: another subject's 100"}
  evaluation.mixed_misclassified: {paper: 15, error: count, count: 100, source: Fig. 7}
