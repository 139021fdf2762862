"""The statistical mode's tracker model: bias interpolated, jitter and losses as calibrated."""

import numpy as np
import pytest

from jattn.perception.tracker_model import GazeModel, TrackerModel


def _directions(count, rng):
    """Head directions over a 40 x 30 deg patch around facing -Z (toward Nico)."""
    yaw, pitch = np.radians(rng.uniform(-20, 20, count)), np.radians(rng.uniform(0, 30, count))
    return np.column_stack([np.sin(yaw) * np.cos(pitch), np.sin(pitch), -np.cos(yaw) * np.cos(pitch)])


def _bias(truth):
    return 0.02 * np.column_stack([np.sin(8 * truth[:, 0]), truth[:, 1], np.zeros(len(truth))])


def test_the_model_recovers_a_known_bias_and_matches_the_calibration_error():
    rng = np.random.default_rng(3)
    truth = _directions(3000, rng)
    tracked = truth + _bias(truth) + rng.normal(0, 0.002, truth.shape)
    tracked /= np.linalg.norm(tracked, axis=1, keepdims=True)  # the tracker reports unit vectors
    tracked[:30] = np.nan  # 1% lost
    model = TrackerModel.fit(truth, tracked, neighbours=5, rng=rng)
    fresh = _directions(500, rng)
    shifted = fresh + _bias(fresh)
    expected = shifted / np.linalg.norm(shifted, axis=1, keepdims=True) - fresh
    assert np.sqrt(np.mean(np.sum((model.bias(fresh) - expected) ** 2, axis=1))) < 0.003  # of a 0.016 rms bias
    assert model.loss_rate == pytest.approx(0.01)
    # The drawn error is as large as the calibration's (mean squared over frames, within 10%).
    drawn = model.observe(fresh, rng)
    seen = np.all(np.isfinite(drawn), axis=1)
    calibration = np.nanmean(np.sum((tracked - truth) ** 2, axis=1))
    assert np.mean(np.sum((drawn[seen] - fresh[seen]) ** 2, axis=1)) == pytest.approx(calibration, rel=0.1)
    assert np.allclose(np.linalg.norm(drawn[seen], axis=1), 1.0)
    assert 0 < np.mean(~seen) < 0.04


def test_the_same_generator_draws_the_same_tracking():
    rng = np.random.default_rng(4)
    truth = _directions(200, rng)
    model = TrackerModel.fit(truth, truth + _bias(truth), neighbours=3)
    fresh = _directions(50, rng)
    np.testing.assert_array_equal(model.observe(fresh, np.random.default_rng(9)),
                                  model.observe(fresh, np.random.default_rng(9)))


def test_too_few_tracked_frames_are_refused():
    truth = _directions(20, np.random.default_rng(5))
    tracked = np.full_like(truth, np.nan)
    tracked[:6] = truth[:6]
    with pytest.raises(ValueError, match="6 tracked calibration frames"):
        TrackerModel.fit(truth, tracked, neighbours=5)


def test_the_gaze_model_keeps_the_ray_start_bias_and_loses_the_lost():
    rng = np.random.default_rng(3)
    truth = rng.normal([0.0, 0.4, -1.0], 0.1, (400, 3))
    truth /= np.linalg.norm(truth, axis=1, keepdims=True)
    read = truth + 0.01
    read /= np.linalg.norm(read, axis=1, keepdims=True)
    read[::10] = np.nan  # a tenth not read
    origins = rng.normal(0.0, 0.01, (400, 3)) + [0.0, -0.2, 1.0]
    model = GazeModel.fit(truth, read, origins, origins + [0.004, -0.002, 0.01], 5, rng)
    np.testing.assert_allclose(model.origin_bias_m, [0.004, -0.002, 0.01], atol=1e-12)
    assert model.origin_sd_m < 1e-9
    assert model.directions.loss_rate == pytest.approx(0.1)
    directions, starts = model.observe(truth, origins, np.random.default_rng(0))
    lost = ~np.all(np.isfinite(directions), axis=1)
    assert np.array_equal(lost, ~np.all(np.isfinite(starts), axis=1))
    bias = np.tile([0.004, -0.002, 0.01], ((~lost).sum(), 1))
    np.testing.assert_allclose(starts[~lost] - origins[~lost], bias, atol=1e-12)
