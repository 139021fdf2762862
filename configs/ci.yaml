# CI configuration: the default experiment with reduced sizes, on the same code paths.
extends: default.yaml

run:
  name: ci

babble:
  samples: 20

render:
  width_px: 320
  height_px: 240
