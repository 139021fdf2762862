"""The caregiver's eyes as both sides know them: anatomy in her head frame H.

``world/caregiver.py`` draws her eyes from these numbers and ``perception/eye_gaze.py`` reads
them with the same model -- a model-based gaze tracker knows the eye it looks at, as the head
tracker knows its headset (``core/headset.py``). Head frame H: z forward, y down, x her right.

Sizes (adult means):
- eyeball: 24 mm across (axial length 23.9 mm: Bekerman, Gottlieb & Vaiman 2014, J. Ophthalmol.
  2014:503645);
- iris: 11.7 mm across (horizontal visible iris diameter: Rüfer, Schröder & Erb 2005, Cornea
  24(3)), drawn as a sphere whose silhouette is that disc, centred where the iris plane cuts
  the eyeball axis (sqrt(12^2 - 5.85^2) = 10.5 mm from the eyeball's centre);
- pupil: 3.5 mm across (indoor light: Watson & Yellott 2012, J. Vision 12(10));
- interpupillary distance: 63 mm (Dodgson 2004, Proc. SPIE 5291);
- the eye opening: her skull is a sphere, so the opening is where the eyeball pokes out of it,
  a circle 22 mm across (chosen: the palpebral fissure is ~30 mm wide and ~10 mm high, Oyster
  1999, The Human Eye; a round opening must stay wide enough to show the iris when the eye
  turns ~25 deg). Her eyes sit 32 mm below the skull's centre, below the headset's frame: the
  headset's "eye" markers are on it, above her eyes, and hide none of them from Nico.

Colours: the sclera near white, the iris a dark unsaturated grey-brown and the pupil black:
no colour mask of a toy or marker takes any of them (``perception.blobs.may_show_as``).
"""

from __future__ import annotations

import numpy as np

SKULL_RADIUS_M = 0.09  # the caregiver's skull sphere (world/caregiver.py)
EYEBALL_RADIUS_M = 0.012
IRIS_RADIUS_M = 0.00585
PUPIL_RADIUS_M = 0.00175
INTERPUPILLARY_M = 0.063
OPENING_RADIUS_M = 0.011
EYE_DROP_M = 0.032  # her eyes' centres below the skull's centre (H +y)

IRIS_DEPTH_M = float(np.sqrt(EYEBALL_RADIUS_M**2 - IRIS_RADIUS_M**2))  # eyeball centre -> iris centre
# The pupil's sphere just shows in front of the iris sphere's pole.
PUPIL_DEPTH_M = IRIS_DEPTH_M + IRIS_RADIUS_M - PUPIL_RADIUS_M + 0.0003

# Two spheres (skull R, eyeball r, centres d apart) cut in a circle of radius OPENING_RADIUS_M
# at distance a from the skull's centre: a^2 = R^2 - rho^2, d^2 - 2 a d + R^2 - r^2 = 0 (the
# smaller root: the eyeball less than half out).
_A = float(np.sqrt(SKULL_RADIUS_M**2 - OPENING_RADIUS_M**2))
EYE_CENTRE_DISTANCE_M = float(_A - np.sqrt(_A**2 - SKULL_RADIUS_M**2 + EYEBALL_RADIUS_M**2))
OPENING_DISTANCE_M = _A  # the opening circle's centre from the skull's centre

_HALF = INTERPUPILLARY_M / 2
_FORWARD = float(np.sqrt(EYE_CENTRE_DISTANCE_M**2 - _HALF**2 - EYE_DROP_M**2))
# Her right eye first (H +x), then her left.
EYE_CENTRES_H = np.array([[_HALF, EYE_DROP_M, _FORWARD], [-_HALF, EYE_DROP_M, _FORWARD]])
CYCLOPEAN_H = EYE_CENTRES_H.mean(axis=0)  # where her gaze ray starts

SCLERA_RGBA = (0.93, 0.93, 0.91, 1.0)
IRIS_RGBA = (0.28, 0.24, 0.21, 1.0)
PUPIL_RGBA = (0.03, 0.03, 0.03, 1.0)


def eye_centres_m(head_centre_m: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """(2, 3) her eyeballs' centres (robot frame) for a head at ``head_centre_m`` with rotation
    ``rotation`` (columns: H's axes in the robot frame)."""
    return np.asarray(head_centre_m) + EYE_CENTRES_H @ rotation.T


def cyclopean_m(head_centre_m: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Where her gaze ray starts (robot frame): between her eyes."""
    return np.asarray(head_centre_m) + rotation @ CYCLOPEAN_H
