# The numbers Doniec, Sun & Scassellati (Humanoids 2006) report, for reports to stand beside
# what jattn measures. Section or figure of the paper beside each.
babbling_samples: 120                 # III-A, V
joint_attention_samples: 100          # III-B: "when the system has 100 training samples"
total_samples: 220                    # abstract, V
system_rate_hz: 10                    # III-B: "ten frames / samples per second"
social_delay_mean_s: 2.08             # IV-A, Fig. 5
social_delay_sd_s: 0.67               # IV-A, Fig. 5
extraction_delay_s: 2.0               # IV-A: head pose recorded "after a 2s delay"
velocity_box_filter_frames: 20        # IV-A
velocity_window_s: 12                 # IV-A, Fig. 4
same_subject_accuracy: 0.95           # IV-B: 80 train / 20 test within each subject
cross_subject_accuracy: 0.62          # IV-B: trained on one subject, tested on another
mixed_accuracy: 0.85                  # IV-B, Fig. 7: 100 mixed train, 100 mixed test, 15 wrong
mixed_misclassified: 15               # Fig. 7
objects: 6                            # Fig. 2
neighbour_distance_m: 0.25            # IV-B: "about 250mm"
nagai_2003_samples: 200000            # II, Fig. 8: ~0.8 success with 3 objects
nagai_2003_accuracy_3_objects: 0.8
triesch_2006_time_steps: [10000, 100000]  # II, Fig. 8 (reinforcement learning, grid world)
