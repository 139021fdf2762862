import numpy as np
import pytest

from jattn.learning.forward_model import (
    EvidenceRBFNet,
    MLPNet,
    RBFNet,
    Scaling,
    finite_difference_jacobian,
    model_from_arrays,
)


def _arm(theta):
    """A smooth stand-in for arm kinematics: 6 angles -> a 3-D point (m)."""
    a, b, c, d, e, f = theta.T
    return np.stack([0.15 * np.cos(a) + 0.1 * np.cos(a + d) + 0.03 * np.sin(e),
                     0.15 * np.sin(a) * np.cos(b) + 0.1 * np.sin(a + d) + 0.02 * np.cos(f),
                     0.12 * np.sin(b) + 0.05 * np.sin(c + d)], axis=1)


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(0)
    lower, upper = -np.ones(6), np.ones(6)
    theta = rng.uniform(lower, upper, size=(150, 6))
    return theta, _arm(theta), Scaling.fit_range(lower, upper), rng


@pytest.mark.parametrize("model", [RBFNet(2.0, 1e-10), EvidenceRBFNet(restarts=0), MLPNet(24, 1e-5)],
                         ids=["rbf", "rbf_ard", "mlp"])
def test_learns_a_smooth_map_and_its_jacobian_matches_finite_differences(data, model):
    theta, hand, scaling, rng = data
    model.fit(theta, hand, scaling, np.random.default_rng(1))
    fresh = rng.uniform(-0.8, 0.8, size=(200, 6))
    error_mm = np.linalg.norm(model.predict(fresh) - _arm(fresh), axis=1) * 1000
    assert np.median(error_mm) < 3.0  # the map spans ~500 mm
    for pose in fresh[:10]:
        numeric = finite_difference_jacobian(model, pose)
        assert model.jacobian(pose).shape == (3, 6)
        assert np.linalg.norm(model.jacobian(pose) - numeric) / np.linalg.norm(numeric) < 1e-5


@pytest.mark.parametrize("model", [RBFNet(2.0, 1e-10), EvidenceRBFNet(restarts=0), MLPNet(8, 1e-4)],
                         ids=["rbf", "rbf_ard", "mlp"])
def test_round_trip_through_arrays(data, model):
    theta, hand, scaling, _ = data
    model.fit(theta, hand, scaling, np.random.default_rng(1))
    stored = {f"model_{key}": value for key, value in model.to_arrays().items()}
    again = model_from_arrays(stored)
    np.testing.assert_array_equal(again.predict(theta[:5]), model.predict(theta[:5]))
    np.testing.assert_array_equal(again.jacobian(theta[0]), model.jacobian(theta[0]))


def test_the_evidence_gives_a_joint_that_does_not_move_the_hand_wide_units(data):
    theta, _, scaling, _ = data
    still = theta.copy()
    still[:, 5] = 0.0  # the map ignores the last joint
    model = EvidenceRBFNet(restarts=0).fit(theta, _arm(still), scaling, np.random.default_rng(1))
    assert model.width.shape == (6,)
    assert model.width[5] > 5 * np.median(model.width[:5])
