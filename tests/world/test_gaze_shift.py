"""Her gaze in a gaze shift: a main-sequence saccade with her head's turn, then the
vestibulo-ocular reflex holds her gaze on the toy while her head goes on turning; L's eyes follow
the arm."""

import numpy as np

from jattn.core.geometry import angle_deg, slerp, unit
from jattn.world.gaze_shift import SACCADE_BASE_S, SACCADE_S_PER_DEG, gaze_of, gaze_share
from jattn.world.subjects import Turn

HEAD = np.array([0.02, -0.22, 1.05])
NICO = np.array([0.03, 0.0, 0.0])
TOY = np.array([-0.25, 0.21, 0.35])
TURNS = (Turn(1.0, 0.5, 0.0, 1.0), Turn(4.0, 0.5, 1.0, 0.0))  # towards the toy, then back


def test_the_saccade_lands_when_the_main_sequence_says():
    amplitude = 40.0
    times = np.arange(0, 5, 0.001)
    share = gaze_share(TURNS, "M", 0.5, 0.9, amplitude, times)
    landed = times[np.argmax(share >= 1 - 1e-9)]
    assert abs(landed - (1.0 + SACCADE_BASE_S + SACCADE_S_PER_DEG * amplitude)) < 0.002
    assert share[times < 1.0].max() == 0.0  # not before her head starts
    assert share[(times > 1.2) & (times < 4.0)].min() == 1.0  # held while her head turns on


def test_her_gaze_stays_on_the_toy_while_her_head_turns():
    to_nico, to_toy = unit(NICO - HEAD), unit(TOY - HEAD)
    heads = slerp(to_nico, to_toy, np.linspace(0.0, 0.6, 7))  # the head still turning (share 0.6)
    gaze = gaze_of(HEAD, heads, np.ones(len(heads)), NICO, TOY)
    on_toy = [angle_deg(d, unit(TOY - o))[0] for d, o in zip(gaze.directions, gaze.origins_m, strict=True)]
    assert max(on_toy) < 1e-6
    in_head = angle_deg(gaze.directions, heads)
    assert np.all(np.diff(in_head) < 0)  # the eyes counter-rotate as the head comes round
    for eye, direction in zip(gaze.eyes[:, 0], gaze.directions, strict=True):
        assert angle_deg(eye, direction)[0] < 5.0  # each eye converges on the same point


def test_l_follows_the_arm_with_her_eyes_before_her_head_turns():
    times = np.array([0.5, 0.7, 0.9, 1.0, 2.0])
    share = gaze_share(TURNS, "L", 0.5, 0.9, 40.0, times)
    assert share[0] == 0.0 and 0 < share[1] < 1 and share[2] == 1.0 and share[3] == 1.0
