# CI configuration: the default experiment with reduced sizes, same code paths.
# Only what differs from configs/default.yaml is meaningful here; everything else is repeated
# so this file stands alone.

run:
  name: ci
  seed: 7

world:
  arm: right
  camera: {width_px: 320, height_px: 240, vfov_deg: 75.0, near_m: 0.02, far_m: 3.0}
  table: {top_y_m: 0.25, near_edge_z_m: 0.12, depth_m: 0.85, width_m: 1.0, rgb: [0.55, 0.50, 0.45]}
  toys:
    LL: {animal: lion,   x_m: -0.25,  z_m: 0.35, rgb: [1.0, 0.5, 0.0]}
    M:  {animal: pig,    x_m: 0.0,    z_m: 0.35, rgb: [1.0, 0.0, 0.6]}
    RR: {animal: genie,  x_m: 0.25,   z_m: 0.35, rgb: [0.1, 0.3, 1.0]}
    L:  {animal: cow,    x_m: -0.125, z_m: 0.55, rgb: [0.2, 0.8, 0.2]}
    R:  {animal: dog,    x_m: 0.125,  z_m: 0.55, rgb: [0.85, 0.1, 0.1]}
    B:  {animal: rabbit, x_m: 0.0,    z_m: 0.75, rgb: [0.0, 0.8, 0.8]}
  hand_marker: {radius_m: 0.025, right_rgb: [1.0, 1.0, 0.0], left_rgb: [0.55, 0.0, 1.0]}

babble:
  samples: 20
  max_attempts_per_sample: 50
  gaze: {neck_yaw_deg: -25.0, neck_pitch_deg: 10.0, eye_pitch_deg: 10.0}
  joint_ranges:
    shoulder_flexion_deg: [0.0, 95.0]
    shoulder_abduction_deg: [-20.0, 50.0]
    humeral_rotation_deg: [-40.0, 60.0]
    elbow_flexion_deg: [0.0, 110.0]
    wrist_flexion_deg: [-60.0, 60.0]
    wrist_deviation_deg: [-20.0, 25.0]

render:
  observer_eye_m: [0.35, -0.45, 1.1]
  observer_target_m: [0.0, 0.15, 0.3]
  width_px: 320
  height_px: 240
  gaze: {neck_pitch_deg: 30.0}
  arm_deg: [60.0, 10.0, 0.0, 30.0, 0.0, 0.0]
  preview_eye_m: [0.3, 0.0, 0.6]
  preview_target_m: [0.0, 0.1, 0.05]
