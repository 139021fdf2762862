# The fitted world: the design point of `make calibration` (configs/calibrations/doniec2006.yaml) whose own
# runs were least implausible against the paper's same-subject and mixed accuracies and social
# delay (docs/calibration.md). It is not the default world and was not made from the literature:
# it is the answer to "which plausible world gives the paper's numbers?", for whoever wants to run
# in it (`make all CONFIG=configs/paper.yaml` -> runs/paper/; `make paper-seeds` over seeds 0-2).
# The file is runs/calibration/fitted.yaml as `jattn calibrate` wrote it, with `extends:` made
# relative. Its values, in the calibration's parameters:
#   seat_scale = 0.201718
#   head_share_spread = 0.486505
#   head_share_shift = 0.007124
#   sway_sd_deg = 0.042346
#   dwell_scale = 1.338917
#   latency_shift_s = -0.35758
extends: default.yaml
run: {name: paper}
caregiver:
  subjects:
    M:
      seat_offset_m: [0.006052, 0.004034, 0.0]
      head_share: 0.72875
      dwell_s: 4.016751
      latency_mean_s: 1.24242
    P:
      seat_offset_m: [-0.008069, -0.006052, 0.010086]
      head_share: 0.607124
      dwell_s: 2.677834
      latency_mean_s: 0.54242
    L:
      seat_offset_m: [0.0, 0.008069, -0.008069]
      head_share: 0.485498
      dwell_s: 1.205025
      latency_mean_s: 1.54242
    A:
      seat_offset_m: [0.010086, -0.010086, 0.006052]
      head_share: 0.655775
      dwell_s: 2.945617
      latency_mean_s: 0.34242
    S:
      seat_offset_m: [-0.010086, 0.0, -0.004034]
      head_share: 0.558473
      dwell_s: 1.6067
      latency_mean_s: 0.84242
  sway_sd_deg: 0.042346
