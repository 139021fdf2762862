seed-7:
  eyes_drawn:
    episodes: 500
    same_episodes: true
    both_tracked: 500
    tracked_before_rate: 1.0
    tracked_after_rate: 1.0
    sample_moved_deg_median: 4.353408482428142e-06
    sample_moved_deg_p95: 0.9364938450225094
    error_deg_rms_without_eyes: 2.3955356430717227
    error_deg_rms_with_eyes: 2.3691997042973374
  cost:
    headpose:
      head_only_s: 143.7
      eyes_s: 491.2
    evaluation:
      head_only_s: 159.6
      eyes_s: 276.0
  statistical:
    wall_s: 562.2
    gaze_error_deg_rms:
      rendered: 3.7665007743897903
      statistical: 3.0257770012854945
    gaze_read_rate:
      rendered: 0.8705263157894737
      statistical: 0.9589473684210527
    head/same_subject:
      rendered: 0.7970000000000002
      rendered_interval:
      - 0.74475
      - 0.8452500000000001
      statistical: 0.8045
      inside: true
    head/cross_subject:
      rendered: 0.3397109220704554
      rendered_interval:
      - 0.2979797406883328
      - 0.4022306643661798
      statistical: 0.33007720608664115
      inside: true
    head/mixed:
      rendered: 0.5541176470588235
      rendered_interval:
      - 0.4526470588235294
      - 0.6594117647058824
      statistical: 0.5849462365591398
      inside: true
    head/moved_seat:
      rendered: 0.21392879256965944
      rendered_interval:
      - 0.15779102167182663
      - 0.28477863777089785
      statistical: 0.19
      inside: true
    head+eyes/same_subject:
      rendered: 0.9470000000000001
      rendered_interval:
      - 0.90425
      - 0.9752500000000001
      statistical: 0.9724999999999998
      inside: true
    head+eyes/cross_subject:
      rendered: 0.7090170181052885
      rendered_interval:
      - 0.6738258149609829
      - 0.7556640530922824
      statistical: 0.6340906863087267
      inside: false
    head+eyes/mixed:
      rendered: 0.9447058823529412
      rendered_interval:
      - 0.8761764705882353
      - 0.9944117647058823
      statistical: 0.9693548387096774
      inside: true
    head+eyes/moved_seat:
      rendered: 0.23333746130030958
      rendered_interval:
      - 0.12304102167182664
      - 0.34651934984520116
      statistical: 0.2955
      inside: true
    ray/same_subject:
      rendered: 0.9530000000000001
      rendered_interval:
      - 0.91475
      - 0.99
      statistical: 0.9679999999999997
      inside: true
    ray/cross_subject:
      rendered: 0.9288414410558842
      rendered_interval:
      - 0.8664587730497214
      - 0.9602512889198948
      statistical: 0.9370990431031687
      inside: true
    ray/mixed:
      rendered: 0.9652941176470587
      rendered_interval:
      - 0.9288235294117647
      - 1.0
      statistical: 0.9731182795698923
      inside: true
    ray/moved_seat:
      rendered: 0.9101470588235294
      rendered_interval:
      - 0.8187306501547987
      - 0.963235294117647
      statistical: 0.8615
      inside: true
seed-0:
  eyes_drawn:
    episodes: 500
    same_episodes: true
    both_tracked: 500
    tracked_before_rate: 1.0
    tracked_after_rate: 1.0
    sample_moved_deg_median: 0.07879448857331892
    sample_moved_deg_p95: 1.340141320897763
    error_deg_rms_without_eyes: 2.264412581654163
    error_deg_rms_with_eyes: 2.2498224962916833
  cost:
    headpose:
      head_only_s: 184.8
      eyes_s: 498.2
    evaluation:
      head_only_s: 139.2
      eyes_s: 513.1
seed-1:
  eyes_drawn:
    episodes: 500
    same_episodes: true
    both_tracked: 500
    tracked_before_rate: 1.0
    tracked_after_rate: 1.0
    sample_moved_deg_median: 5.7905745997743736e-06
    sample_moved_deg_p95: 0.7447077211137451
    error_deg_rms_without_eyes: 2.5350327983526224
    error_deg_rms_with_eyes: 2.5488421174650675
  cost:
    headpose:
      head_only_s: 188.0
      eyes_s: 520.5
    evaluation:
      head_only_s: 141.7
      eyes_s: 517.0
seed-2:
  eyes_drawn:
    episodes: 500
    same_episodes: true
    both_tracked: 500
    tracked_before_rate: 1.0
    tracked_after_rate: 1.0
    sample_moved_deg_median: 0.0010781964579035404
    sample_moved_deg_p95: 1.3614266730454545
    error_deg_rms_without_eyes: 2.3259558821490143
    error_deg_rms_with_eyes: 2.353058533413326
  cost:
    headpose:
      head_only_s: 218.5
      eyes_s: 518.5
    evaluation:
      head_only_s: 132.0
      eyes_s: 291.8
inside:
  count: 11
  of: 12
