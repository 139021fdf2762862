"""Stages that run in parallel processes give the same artifact bytes with one process or two:
each unit of work (a babbling seed, a caregiver, a repeat) has its own scene and generators."""

import pytest

from jattn.cli import main
from tests.stages.conftest import CI


@pytest.mark.parametrize(("stage", "artifact", "small"), [
    ("collect-headpose", "headpose", ["--subjects", "M,L", "--set", "collect.samples_per_subject=2",
                                      "--set", "collect.mixed_test_samples=2"]),
    ("evaluate", "evaluation", ["--set", "evaluate.repeats=3", "--set", "evaluate.closed_loop_trials=1"]),
    ("reach-curve", "reach_curve", ["--set", "curve.seeds=2", "--set", "curve.budgets=[10]"]),
])
def test_one_process_or_two_give_the_same_bytes(own_run, stage, artifact, small):
    assert main([stage, *CI, *small, "--jobs", "1"]) == 0
    one = (own_run / f"{artifact}.npz").read_bytes()
    assert main([stage, *CI, *small, "--jobs", "2"]) == 0
    assert (own_run / f"{artifact}.npz").read_bytes() == one
