"""Forward-model selection and Nico's own verdict on whether a babbling set can point."""

import numpy as np
import pytest

from jattn.config import ForwardModelConfig
from jattn.learning import model_selection
from jattn.learning.forward_model import Scaling
from jattn.learning.model_selection import edge_split, pointing_support
from jattn.world.nico.model import ELBOW_FLEXION


def _arm(theta):
    """A smooth stand-in for arm kinematics: 6 angles -> a 3-D point (m)."""
    a, b, c, d, e, f = theta.T
    return np.stack([0.15 * np.cos(a) + 0.1 * np.cos(a + d) + 0.03 * np.sin(e),
                     0.15 * np.sin(a) * np.cos(b) + 0.1 * np.sin(a + d) + 0.02 * np.cos(f),
                     0.12 * np.sin(b) + 0.05 * np.sin(c + d)], axis=1)


def test_the_edge_error_is_the_error_on_the_straightest_elbows_trained_without_them():
    rng = np.random.default_rng(1)
    theta = rng.uniform(-1, 1, size=(120, 6))
    hand = _arm(theta)
    scaling = Scaling.fit_range(-np.ones(6), np.ones(6))
    settings = ForwardModelConfig(rbf_widths=(2.0,), rbf_ridges=(1e-8,), edge_share=0.2)
    best = model_selection.select(theta, hand, scaling, settings, rng, ("rbf",))[0]
    smooth = model_selection.edge_rmse_mm(best, theta, hand, scaling, settings, rng)
    # The same arm, but bent where only the held-out edge samples lie: no training sample can
    # tell, so the held-out error grows by about the 40 mm bend.
    _, edge = edge_split(theta, 0.2)
    bent = hand.copy()
    bent[edge, 2] += 0.04
    assert model_selection.edge_rmse_mm(best, theta, bent, scaling, settings, rng) > smooth + 20.0


def test_the_edge_fold_holds_out_the_straightest_elbows():
    theta = np.random.default_rng(0).uniform(0, 1, size=(50, 6))
    train, test = edge_split(theta, 0.2)
    assert len(test) == 10 and len(train) == 40
    assert np.intersect1d(train, test).size == 0
    assert theta[test, ELBOW_FLEXION].max() < theta[train, ELBOW_FLEXION].min()


def test_pointing_support_names_each_shortfall():
    settings = ForwardModelConfig(pointing_min_extended_samples=10, pointing_max_edge_rmse_mm=25.0)
    assert pointing_support(30, 12.0, settings) == []
    few, = pointing_support(3, 12.0, settings)
    assert "only 3 of its poses" in few and "pointing_min_extended_samples" in few
    far, = pointing_support(30, 40.0, settings)
    assert "40 mm" in far and "pointing_max_edge_rmse_mm" in far
    assert len(pointing_support(3, float("nan"), settings)) == 2  # NaN is not "good enough"


@pytest.mark.parametrize("families", [("rbf",), ("rbf", "mlp")])
def test_selection_scores_only_the_requested_families(families):
    rng = np.random.default_rng(2)
    theta = rng.uniform(-1, 1, size=(40, 6))
    settings = ForwardModelConfig(rbf_widths=(2.0,), rbf_ridges=(1e-8,), mlp_hidden=(4,),
                                  mlp_l2=(1e-3,), mlp_restarts=1)
    candidates = model_selection.select(theta, _arm(theta), Scaling.fit_range(-np.ones(6), np.ones(6)),
                                        settings, rng, families)
    assert {c.family for c in candidates} == set(families)
    assert [c.cv_rmse_mm for c in candidates] == sorted(c.cv_rmse_mm for c in candidates)
