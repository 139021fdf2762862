"""collect-headpose: Nico's threshold for "still" is learned from what it sees, not from the world."""

import shutil

import numpy as np

from jattn.artifacts.kinds import HEADPOSE
from jattn.cli import main
from tests.stages.conftest import CI

# Nico learns each caregiver's "still" while she sits before her first point: one point each.
SMALL = ["--subjects", "M,P", "--set", "collect.samples_per_subject=1", "--set", "collect.mixed_test_samples=0"]
# The world's delay parameters: when heads turn and how long they dwell.
OTHER_DELAYS = ["--set", "caregiver.subjects.M.latency_mean_s=0.5", "--set", "caregiver.subjects.M.dwell_s=1.2",
                "--set", "caregiver.subjects.P.latency_mean_s=2.0", "--set", "caregiver.turn_base_s=0.3"]


def _collect(run_dir, name, extra):
    folder = run_dir.parent / name
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir()
    for artifact in ("babble", "reach_model", "pointing"):
        for suffix in (".npz", ".yaml"):
            shutil.copy(run_dir / f"{artifact}{suffix}", folder)
    assert main(["collect-headpose", *CI, "--run", name, *SMALL, *extra]) == 0
    return HEADPOSE.load(folder)


def test_the_threshold_stays_when_only_the_worlds_delays_change(own_run):
    base, other = _collect(own_run, "delays-a", []), _collect(own_run, "delays-b", OTHER_DELAYS)
    assert not np.allclose(base.arrays["delay_true_s"], other.arrays["delay_true_s"])  # another world
    assert base.metrics["stillness"] == "learned"
    thresholds = base.metrics["rest_speed_deg_s_by_subject"]
    assert thresholds == other.metrics["rest_speed_deg_s_by_subject"]  # ... the same threshold
    assert 0 < thresholds["M"] < 30 and thresholds["M"] != thresholds["P"]  # hers, per caregiver
