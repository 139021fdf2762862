# Her eyes too over seeds 0-2 (`make eyes-seeds`): the eyes run again on other afternoons, Nico
# babbling anew, the same five people, her gaze read by its foveal cameras.
name: eyes-seeds
config: ../eyes.yaml
seeds: [0, 1, 2]
stages: [babble, train-reach, point, collect-headpose, train-rbfn, evaluate]
metrics:
  - headpose.headpose_error_deg_rms
  - headpose.gaze_error_deg_rms
  - headpose.gaze_error_deg_median
  - headpose.gaze_read_rate
  - evaluation.same_subject_accuracy
  - evaluation.cross_subject_accuracy
  - evaluation.mixed_accuracy
  - evaluation.closed_loop_success_rate
  - evaluation.same_subject_accuracy__head
  - evaluation.cross_subject_accuracy__head
  - evaluation.mixed_accuracy__head
  - evaluation.closed_loop_accuracy__head
  - evaluation.moved_seat_accuracy__head
  - evaluation.same_subject_accuracy__head_eyes
  - evaluation.cross_subject_accuracy__head_eyes
  - evaluation.mixed_accuracy__head_eyes
  - evaluation.closed_loop_accuracy__head_eyes
  - evaluation.moved_seat_accuracy__head_eyes
  - evaluation.same_subject_accuracy__ray
  - evaluation.cross_subject_accuracy__ray
  - evaluation.mixed_accuracy__ray
  - evaluation.closed_loop_accuracy__ray
  - evaluation.moved_seat_accuracy__ray
