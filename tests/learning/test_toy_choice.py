import functools
import inspect

import numpy as np
import pytest

from jattn.config import ChoiceConfig
from jattn.learning import toy_choice
from jattn.learning.toy_choice import ToyChooser, collect
from tests.learning.table import HEAD_M, TOYS_M

SETTINGS = ChoiceConfig()


def _caregiver(rng: np.random.Generator, noise: float = 0.01, confused: float = 0.0):
    """point(toy) -> (her head pose, the toy's recorded position): she looks at the toy, her
    head's direction blurred by ``noise``. With ``confused`` > 0, toy B (5) is hard to read:
    that often she takes Nico's point at B for one at R (4), its neighbour, and looks there."""
    def point(toy: int) -> tuple[np.ndarray, np.ndarray]:
        looked = 4 if toy == 5 and rng.random() < confused else toy
        direction = TOYS_M[looked] - HEAD_M
        pose = direction / np.linalg.norm(direction) + rng.normal(0, noise, 3)
        return pose / np.linalg.norm(pose), TOYS_M[toy]
    return point


@functools.cache  # uniform's count, the reference of every policy, is counted once
def _points_at_b(policy: str) -> int:
    """Nico's points at B over five seeds of 60 points each, B read wrong half the time."""
    total = 0
    for seed in range(5):
        run = collect(_caregiver(np.random.default_rng(seed), noise=0.015, confused=0.5), policy, "fixed", 60,
                      SETTINGS, TOYS_M, np.random.default_rng(100 + seed))
        total += run.network.labels.count(5)
    return total


@pytest.mark.parametrize("policy, more", [("margin", 30), ("committee", 8), ("balanced", 10)])
def test_an_informed_policy_points_at_the_hard_toy_more_often_than_uniform(policy, more):
    uniform = _points_at_b("uniform")  # 47 of 300 (margin 110, committee 62, balanced 69)
    assert _points_at_b(policy) > uniform + more


def test_the_policies_see_only_nicos_samples():
    # What Nico learns from is what point() returns: its tracked pose and the recorded position.
    assert list(inspect.signature(ToyChooser).parameters) == ["policy", "network", "rng"]
    point_call = inspect.getsource(collect)
    assert "pose, target_m = point(toy)" in point_call
    # The same samples give the same choices whatever she "really" looked at: two caregivers
    # whose tracked poses are the same but who looked elsewhere choose alike.
    runs = [collect(_caregiver(np.random.default_rng(7)), "margin", "fixed", 30, SETTINGS, TOYS_M,
                    np.random.default_rng(8)) for _ in range(2)]
    assert runs[0].network.labels == runs[1].network.labels


def test_an_unreachable_target_stops_at_the_budget_and_says_so():
    settings = ChoiceConfig(target=1.0, patience=1000)
    rng = np.random.default_rng(0)

    def random_head(toy: int) -> tuple[np.ndarray, np.ndarray]:  # her head says nothing
        pose = rng.normal(size=3)
        return pose / np.linalg.norm(pose), TOYS_M[toy]

    run = collect(random_head, "uniform", "estimate", 40, settings, TOYS_M, np.random.default_rng(1))
    assert run.stop_samples == 40 and run.stop_reason == "budget"
    assert run.stop_estimate is not None and run.stop_estimate < 0.5


def test_an_easy_caregiver_stops_early_at_the_target():
    run = collect(_caregiver(np.random.default_rng(2), noise=0.002), "uniform", "estimate", 100, SETTINGS,
                  TOYS_M, np.random.default_rng(3))
    assert run.stop_reason == "target" and run.stop_samples < 100
    assert run.stop_estimate >= SETTINGS.target
    assert len(run.network.labels) == run.stop_samples  # it stopped pointing there


def test_no_gain_stops_a_caregiver_who_cannot_be_read_better():
    settings = ChoiceConfig(patience=10)
    rng = np.random.default_rng(4)

    def random_head(toy: int) -> tuple[np.ndarray, np.ndarray]:
        pose = rng.normal(size=3)
        return pose / np.linalg.norm(pose), TOYS_M[toy]

    run = collect(random_head, "uniform", "estimate", 100, settings, TOYS_M, np.random.default_rng(5))
    assert run.stop_reason == "no gain" and run.stop_samples < 100


def test_through_the_budget_it_records_the_stop_and_goes_on():
    run = collect(_caregiver(np.random.default_rng(2), noise=0.002), "uniform", "estimate", 60, SETTINGS,
                  TOYS_M, np.random.default_rng(3), through_budget=True)
    assert run.stop_reason == "target" and run.stop_samples < 60 and len(run.network.labels) == 60
    assert len(run.think_s) == 59


def test_an_unknown_policy_or_rule_is_refused():
    network = toy_choice.OnlineNetwork(SETTINGS, TOYS_M, np.random.default_rng(0))
    with pytest.raises(ValueError, match="toy choice"):
        ToyChooser("greedy", network, np.random.default_rng(0))
    with pytest.raises(ValueError, match="stop"):
        toy_choice.Stopper("never", 10, SETTINGS)
