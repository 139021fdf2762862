import numpy as np
import pytest

from jattn.config import CaregiverConfig, SubjectConfig
from jattn.learning.social_delay import box_filter, estimate_delay, head_speed_deg_s
from jattn.world import subjects

REST_DEG = CaregiverConfig().rest_threshold_deg
HEAD, EYES, TOY = np.array([0.02, -0.22, 1.05]), np.array([0.02, 0, 0]), np.array([0.12, 0.21, 0.55])


def _episode(style, rng, delay=2.0, sd=0.0):
    subject = SubjectConfig(style=style, delay_mean_s=delay, delay_sd_s=sd, head_share=0.6,
                            dwell_s=2.0, head_share_sd=0.0)
    return subjects.episode(CaregiverConfig(), subject, HEAD, EYES, TOY, 0, 1.5, 3.1, 11.0, rng)


@pytest.mark.parametrize("style", ["M", "P", "L"])
def test_a_known_delay_is_recovered_from_a_synthetic_trace(style):
    rng = np.random.default_rng(1)
    episode = _episode(style, rng, delay=1.7)
    assert episode.delay_s == pytest.approx(1.7, abs=1e-6)
    estimated = estimate_delay(episode.times_s, episode.directions, 1.5, 3.1, REST_DEG)
    assert estimated == pytest.approx(1.7, abs=0.02)


def test_delay_estimate_is_unbiased_under_tracking_noise_and_lost_frames():
    rng = np.random.default_rng(2)
    errors = []
    for _ in range(60):
        episode = _episode(str(rng.choice(["M", "P", "L"])), rng, delay=2.0, sd=0.5)
        noisy = episode.directions + rng.normal(0, np.radians(0.6), episode.directions.shape)
        noisy /= np.linalg.norm(noisy, axis=1, keepdims=True)
        noisy[rng.random(len(noisy)) < 0.05] = np.nan  # 5% lost frames
        errors.append(estimate_delay(episode.times_s, noisy, 1.5, 3.1, REST_DEG) - episode.delay_s)
    errors = np.array(errors)
    assert np.isfinite(errors).mean() > 0.9
    assert abs(np.nanmean(errors)) < 0.05 and np.nanstd(errors) < 0.2


def test_box_filter_and_speed_skip_missing_frames():
    values = np.array([1.0, np.nan, 3.0, 5.0])
    np.testing.assert_allclose(box_filter(values, 3), [1.0, 2.0, 4.0, 4.0])
    directions = np.array([[0, 0, 1.0], [0, np.sin(0.01), np.cos(0.01)], [np.nan] * 3])
    speed = head_speed_deg_s(directions, 0.1)
    assert np.isnan(speed[0]) and speed[1] == pytest.approx(np.degrees(0.1)) and np.isnan(speed[2])
