"""The headset the caregiver wears and Nico's head tracker is built for: five coloured balls.

Both sides use this one description: ``world/caregiver.py`` builds the headset from
it, ``perception/headpose.py`` fits it (a real tracker knows its own headset, as
Watson knew its face model). Head frame H: z forward (where the face points), y down
(toward the chin), x = y cross z (the caregiver's right).
"""

from __future__ import annotations

import numpy as np

MARKER_RADIUS_M = 0.018
# name: (position in H (m), colour). OpenCV hues 45/75/102/125/150: >= 10 from each other and
# from every toy and hand colour (0/15/30/60/90/113/137/162), so nothing else passes for one.
MARKERS_H: dict[str, tuple[tuple[float, float, float], tuple[float, float, float]]] = {
    "right_eye": ((0.040, -0.015, 0.100), (0.5, 1.0, 0.0)),
    "left_eye": ((-0.040, -0.015, 0.100), (0.0, 1.0, 0.5)),
    "nose": ((0.0, 0.020, 0.125), (0.0, 0.6, 1.0)),
    "chin": ((0.0, 0.075, 0.090), (0.17, 0.0, 1.0)),
    "brow": ((0.0, -0.070, 0.090), (1.0, 0.0, 1.0)),
}
# The markers' centroid in H: where a fit puts "the headset" (its position, robot frame).
HEADSET_CENTROID_H = np.array([offset for offset, _ in MARKERS_H.values()], dtype=np.float64).mean(axis=0)
