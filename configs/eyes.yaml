# Her eyes too (docs/eyes.md): the default experiment with her eyes drawn and read by Nico's foveal
# cameras, every protocol run for each network input (head, head+eyes, ray), and a moved-seat set.
# `make eyes` runs it; `make all` does not (it costs more than a tenth of make all's time).
extends: default.yaml

run:
  name: eyes

eyes:
  read: true
  moved_seat_samples: 20   # per caregiver: she sits 10-30 cm elsewhere (eyes.moved_seat_m)
