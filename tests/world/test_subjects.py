import dataclasses

import numpy as np
import pytest

from jattn.config import CaregiverConfig, SubjectConfig, load_config
from jattn.core.geometry import angle_deg, angles_from_ray_deg, unit
from jattn.core.timing import FRAME_S
from jattn.world import subjects
from tests.conftest import DEFAULT_CONFIG

TOYS = np.array([[-0.25, 0.21, 0.35], [0.0, 0.21, 0.35], [0.25, 0.21, 0.35]])
SHOULDER = np.array([0.12, 0.11, -0.07])


def test_the_person_looks_at_the_toy_the_arm_points_at():
    rng = np.random.default_rng(0)
    for toy in range(3):
        hand = SHOULDER + 0.3 * (TOYS[toy] - SHOULDER) / np.linalg.norm(TOYS[toy] - SHOULDER)
        assert subjects.attended_toy(SHOULDER, hand, TOYS, 0.0, rng) == toy


def test_a_ray_between_two_toys_is_a_coin_flip():
    rng = np.random.default_rng(0)
    middle = (TOYS[1] + TOYS[2]) / 2
    hand = SHOULDER + 0.3 * (middle - SHOULDER) / np.linalg.norm(middle - SHOULDER)
    picks = {subjects.attended_toy(SHOULDER, hand, TOYS, 3.0, rng) for _ in range(40)}
    assert picks == {1, 2}


def test_the_person_reads_the_point_as_a_direction_not_a_distance():
    # A far toy 4 deg off the ray and a near one 10 deg off: the near one is closer to the
    # ray in metres (0.035 vs 0.07 m), but the person picks the far one.
    ray = np.array([0.0, 0.0, 1.0])
    far = SHOULDER + 1.0 * np.array([np.sin(np.radians(4)), 0, np.cos(np.radians(4))])
    near = SHOULDER + 0.2 * np.array([-np.sin(np.radians(10)), 0, np.cos(np.radians(10))])
    toys = np.array([far, near])
    assert subjects.attended_toy(SHOULDER, SHOULDER + 0.3 * ray, toys, 3.0, np.random.default_rng(0)) == 0
    np.testing.assert_allclose(angles_from_ray_deg(SHOULDER, SHOULDER + ray, toys), [4, 10])


EYES = np.array([0.02, 0.0, 0.0])
SEAT = np.array([0.02, -0.22, 1.05])
TABLE = np.array([[-0.25, 0.21, 0.35], [0.0, 0.21, 0.35], [0.25, 0.21, 0.35],
                  [-0.125, 0.21, 0.55], [0.125, 0.21, 0.55], [0.0, 0.21, 0.75]])


def _delays(caregiver, people, per_subject, rng):
    """The paper's delay of ``per_subject`` responses per subject, the arm taking 2.0-2.4 s."""
    delays = []
    for subject in people.values():
        head = subjects.seat(caregiver, subject)
        for _ in range(per_subject):
            complete = 1.5 + rng.uniform(2.0, 2.4)
            plan = subjects.plan_response(caregiver, subject, head, EYES, TABLE[rng.integers(6)], 1.5,
                                          complete, rng)
            delays.append(plan.delay_s)
    return np.array(delays)


def test_a_30_degree_head_turn_follows_the_main_sequence():
    # Human head turns of ~30 deg last ~0.3-0.6 s and peak at ~100-250 deg/s (Zangemeister et al.
    # 1981; Guitton & Volle 1987) -- not the 3-7 s drifts of a turn stretched to fit a delay.
    caregiver = CaregiverConfig(turn_spread=0.0)
    duration = subjects.turn_duration_s(caregiver, 30.0, np.random.default_rng(0))
    assert 0.3 <= duration <= 0.6
    neutral = np.array([0.0, 0.0, -1.0])
    turn = subjects.Turn(1.0, duration, 0.0, 1.0)
    target = np.array([np.sin(np.radians(30)), 0.0, -np.cos(np.radians(30))])
    plan = subjects.HeadPlan(neutral, target, (turn, subjects.Turn(5.0, duration, 1.0, 0.0)), 1.0)
    times = np.arange(0.0, 3.0, 0.001)
    speed = angle_deg(plan.directions_at(times[1:]), plan.directions_at(times[:-1])) / 0.001
    assert 100 <= speed.max() <= 250
    assert speed.max() == pytest.approx(plan.peak_speed_deg_s, rel=1e-3)
    moving = times[1:][speed > 1.0]
    assert moving.max() - moving.min() == pytest.approx(duration, abs=0.05)


def test_the_styles_of_fig4_come_from_when_heads_move():
    caregiver, rng = CaregiverConfig(), np.random.default_rng(5)
    people = load_config(DEFAULT_CONFIG).caregiver.subjects
    start, complete = 1.5, 3.7
    plans = {name: [subjects.plan_response(caregiver, people[name], SEAT, EYES, TABLE[k % 6], start,
                                           complete, rng) for k in range(200)]
             for name in ("M", "P", "L")}
    # M is on the toy before the arm stops; P starts with the arm and settles after it; L
    # starts only after it stops.
    assert np.mean([p.rest_s < complete for p in plans["M"]]) > 0.6
    assert all(p.onset_s < complete < p.rest_s for p in plans["P"])
    assert all(p.onset_s > complete for p in plans["L"])
    # M looks long, L looks back quickly (IV-A).
    dwell = {name: np.median([p.leave_s - p.rest_s for p in plans[name]]) for name in plans}
    assert dwell["M"] > 2.0 > dwell["L"]


def test_the_delay_is_the_middle_of_the_dwell_after_the_arm_stops():
    rng = np.random.default_rng(6)
    subject = SubjectConfig(style="L", latency_mean_s=0.8, latency_sd_s=0.0, head_share=0.5, dwell_s=1.0)
    plan = subjects.plan_response(CaregiverConfig(), subject, SEAT, EYES, TABLE[0], 1.5, 3.5, rng)
    assert plan.delay_s == pytest.approx((plan.rest_s + plan.leave_s) / 2 - 3.5)
    assert plan.onset_s == pytest.approx(3.5 + 0.8)


def test_default_subjects_pool_to_the_papers_delay_distribution():
    config = load_config(DEFAULT_CONFIG).caregiver
    assert {"M", "P", "L"} <= set(config.subjects) and len(config.subjects) == 5
    delays = _delays(config, config.subjects, 400, np.random.default_rng(7))
    assert delays.mean() == pytest.approx(2.08, abs=0.08)  # Fig. 5
    assert delays.std() == pytest.approx(0.67, abs=0.06)


def test_generated_population_has_the_papers_delay_distribution():
    rng = np.random.default_rng(3)
    config = load_config(DEFAULT_CONFIG).caregiver
    delays = _delays(config, subjects.generate_subjects(config, 300, rng), 10, rng)
    assert delays.mean() == pytest.approx(2.08, abs=0.1)
    assert delays.std() == pytest.approx(0.67, abs=0.08)


def test_head_covers_its_share_of_the_gaze_shift_and_comes_back():
    rng = np.random.default_rng(4)
    head, eyes, toy = np.array([0.02, -0.22, 1.05]), np.array([0.02, 0, 0]), TOYS[0]
    subject = SubjectConfig(style="P", latency_mean_s=1.0, latency_sd_s=0.0, head_share=0.4,
                            dwell_s=2.0, head_share_sd=0.0)
    episode = subjects.episode(CaregiverConfig(), subject, head, eyes, toy, 0, 1.5, 3.1, 11.0, rng)
    neutral = (eyes - head) / np.linalg.norm(eyes - head)
    gaze_shift = angle_deg(neutral, (toy - head) / np.linalg.norm(toy - head))[0]
    away = angle_deg(episode.directions, np.tile(neutral, (len(episode.directions), 1)))
    assert away.max() == pytest.approx(0.4 * gaze_shift, rel=1e-6)
    assert away[0] == pytest.approx(0.0, abs=1e-5) and away[-1] == pytest.approx(0.0, abs=1e-5)


def test_directions_of_many_plans_are_each_plans_own_bit_for_bit():
    # Plans of every style, swaying and not, one that never turns away (its target Nico's eyes),
    # at times on the 10 Hz clock and between its frames: one call, each plan's own directions.
    rng = np.random.default_rng(8)
    plans = [subjects.plan_response(CaregiverConfig(sway_sd_deg=sway_deg),
                                    SubjectConfig(style, 0.9, 0.3, 0.5, 1.5), SEAT, EYES,
                                    TABLE[rng.integers(6)], 0.5, 2.0, rng)
             for style in "MPL" for sway_deg in (0.0, 0.5) for _ in range(4)]
    neutral = unit(EYES - SEAT)
    plans.append(dataclasses.replace(plans[-1], target=neutral, neutral=neutral))
    times = [np.arange(0.0, plan.turns[-1].end_s + 1.0 + 1e-9, FRAME_S) if k % 2
             else np.sort(rng.uniform(0.0, 8.0, rng.integers(1, 60))) for k, plan in enumerate(plans)]
    together = subjects.directions_of(plans, np.concatenate(times), np.array([len(t) for t in times]))
    one_by_one = [plan.directions_at(t) for plan, t in zip(plans, times, strict=True)]
    np.testing.assert_array_equal(together, np.concatenate(one_by_one))
