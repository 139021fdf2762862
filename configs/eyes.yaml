# Her eyes too (docs/eyes.md): the default experiment with her eyes drawn and read by Nico's foveal
# cameras, every protocol run for each network input (head, head+eyes, ray), and a moved-seat set.
# `make eyes` runs it; `make all` does not (it costs more than a tenth of make all's time).
extends: default.yaml

run:
  name: eyes

collect:
  # Nico cannot read her eyes when she looks steeply down at the near toys (her face turned from
  # it): 23-31% of the head mover M's samples over seeds 7 and 0-2 go unread. 150 points each
  # leave every caregiver the protocols' 80 + 20 samples that every input can read (docs/eyes.md).
  samples_per_subject: 150

eyes:
  read: true
  moved_seat_samples: 20   # per caregiver: she sits 10-30 cm elsewhere (eyes.moved_seat_m)
