import numpy as np
import pytest

from jattn.config import CaregiverConfig, SubjectConfig, load_config
from jattn.core.geometry import angle_deg, angles_from_ray_deg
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


def test_default_subjects_pool_to_the_papers_delay_distribution():
    people = load_config(DEFAULT_CONFIG).caregiver.subjects
    assert {"M", "P", "L"} <= set(people) and len(people) == 5
    means = np.array([s.delay_mean_s for s in people.values()])
    within = np.array([s.delay_sd_s for s in people.values()])
    assert means.mean() == pytest.approx(2.08, abs=0.01)  # Fig. 5
    assert np.sqrt(np.mean(within**2) + means.var()) == pytest.approx(0.67, abs=0.02)


def test_generated_population_has_the_papers_delay_distribution():
    rng = np.random.default_rng(3)
    people = subjects.generate_subjects(CaregiverConfig(), 400, rng)
    delays = np.concatenate([rng.normal(s.delay_mean_s, s.delay_sd_s, 25) for s in people.values()])
    assert delays.mean() == pytest.approx(2.08, abs=0.05)
    assert delays.std() == pytest.approx(0.67, abs=0.05)


def test_head_covers_its_share_of_the_gaze_shift_and_comes_back():
    rng = np.random.default_rng(4)
    head, eyes, toy = np.array([0.02, -0.22, 1.05]), np.array([0.02, 0, 0]), TOYS[0]
    subject = SubjectConfig(style="P", delay_mean_s=2.0, delay_sd_s=0.0, head_share=0.4,
                            dwell_s=2.0, head_share_sd=0.0)
    episode = subjects.episode(CaregiverConfig(), subject, head, eyes, toy, 0, 1.5, 3.1, 11.0, rng)
    neutral = (eyes - head) / np.linalg.norm(eyes - head)
    gaze_shift = angle_deg(neutral, (toy - head) / np.linalg.norm(toy - head))[0]
    away = angle_deg(episode.directions, np.tile(neutral, (len(episode.directions), 1)))
    assert away.max() == pytest.approx(0.4 * gaze_shift, rel=1e-6)
    assert away[0] == pytest.approx(0.0, abs=1e-5) and away[-1] == pytest.approx(0.0, abs=1e-5)
