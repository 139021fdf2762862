"""Postural sway of her head (world/sway.py) and how her responses carry it (world/subjects.py)."""

import dataclasses

import numpy as np
import pytest

from jattn.config import CaregiverConfig, SubjectConfig
from jattn.core.geometry import angle_deg, unit
from jattn.core.timing import FRAME_S
from jattn.world import subjects, sway

SWAYING = CaregiverConfig(sway_sd_deg=0.5, sway_time_constant_s=1.0)
HEAD, EYES, TOY = np.array([0.02, -0.22, 1.05]), np.array([0.02, 0, 0]), np.array([0.12, 0.21, 0.55])
SUBJECT = SubjectConfig(style="P", latency_mean_s=1.0, latency_sd_s=0.3, head_share=0.6, dwell_s=2.0)


def test_the_sway_is_stationary_with_its_sd_and_time_constant():
    path = np.degrees(sway.path_rad(SWAYING, 40_000, np.random.default_rng(0)))
    assert path.std(axis=0) == pytest.approx([0.5, 0.5], rel=0.05)
    lag = int(round(1.0 / FRAME_S))  # one time constant: correlation 1/e
    for axis in range(2):
        x = path[:, axis]
        assert np.corrcoef(x[:-lag], x[lag:])[0, 1] == pytest.approx(np.exp(-1), abs=0.05)
    # Its first frame is already stationary: over many short paths, the same sd.
    starts = [sway.path_rad(SWAYING, 1, np.random.default_rng(k))[0] for k in range(2000)]
    assert np.degrees(np.std(starts, axis=0)) == pytest.approx([0.5, 0.5], rel=0.08)


def test_sway_turns_the_face_about_her_own_axes():
    forward = unit(EYES - HEAD)
    yawed = sway.apply(forward[None], np.radians([[1.0, 0.0]]))[0]
    pitched = sway.apply(forward[None], np.radians([[0.0, 1.0]]))[0]
    assert angle_deg(yawed, forward)[0] == pytest.approx(1.0, abs=1e-3)
    assert angle_deg(pitched, forward)[0] == pytest.approx(1.0, abs=1e-3)
    assert abs(yawed[1] - forward[1]) < 1e-4  # yaw keeps her face's height
    assert abs(pitched[0] - forward[0]) < 1e-4  # pitch keeps it left-right


def test_without_sway_a_response_is_drawn_as_before_and_with_it_one_draw_more():
    still, swaying = (np.random.default_rng(5) for _ in range(2))
    plan_still = subjects.plan_response(CaregiverConfig(), SUBJECT, HEAD, EYES, TOY, 1.5, 3.7, still)
    plan_swaying = subjects.plan_response(SWAYING, SUBJECT, HEAD, EYES, TOY, 1.5, 3.7, swaying)
    assert plan_still.sway is None and plan_still.turns == plan_swaying.turns
    assert plan_swaying.sway.seed == int(still.integers(2**63))  # the sway's seed is its one draw
    assert still.random() == swaying.random()  # and the generator goes on from the same place
    times = np.arange(0, 11.0, FRAME_S)
    apart = angle_deg(plan_swaying.directions_at(times), plan_still.directions_at(times))
    assert 0.2 < np.sqrt(np.mean(apart**2)) < 1.5  # about sqrt(2) x 0.5 deg


def test_a_responses_sway_is_the_same_whichever_times_are_asked_for():
    plan = subjects.plan_response(SWAYING, SUBJECT, HEAD, EYES, TOY, 1.5, 3.7, np.random.default_rng(1))
    times = np.arange(0, 11.0, FRAME_S)
    whole = plan.directions_at(times)
    np.testing.assert_allclose(plan.directions_at(times[37:38]), whole[37:38], atol=1e-12)
    np.testing.assert_allclose(plan.directions_at(times[:20]), whole[:20], atol=1e-12)


def test_the_still_step_grows_with_the_sway():
    assert sway.still_step_deg(CaregiverConfig()) == sway.STILL_STEP_DEG
    steps = [sway.still_step_deg(dataclasses.replace(SWAYING, sway_sd_deg=sd)) for sd in (0.25, 0.5, 1.0)]
    assert steps == sorted(steps) and steps[1] < 2.0  # far below a turn's 5-15 deg per frame


def test_paths_filtered_at_once_are_each_paths_own_bit_for_bit():
    lengths = [1, 7, 40, 3]
    together = sway.paths_rad(SWAYING, lengths, [np.random.default_rng(seed) for seed in range(4)])
    assert together.shape == (40, 4, 2)
    for column, length in enumerate(lengths):
        np.testing.assert_array_equal(together[:length, column],
                                      sway.path_rad(SWAYING, length, np.random.default_rng(column)))
    with pytest.raises(ValueError, match="one caregiver settings"):
        sway.at_rad_each([sway.Sway(SWAYING, 1), sway.Sway(CaregiverConfig(sway_sd_deg=0.2), 2)],
                         np.zeros(2), np.array([1, 1]))
