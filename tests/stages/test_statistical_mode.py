"""collect.perception: statistical -- the same world as rendered, the tracker drawn from its model."""

import shutil
from pathlib import Path

import numpy as np
import pytest

from jattn.artifacts.kinds import EVALUATION, HEADPOSE
from jattn.cli import main
from jattn.core.geometry import angle_deg
from jattn.stages import evaluate
from tests.conftest import CI_CONFIG, shared_once

STATISTICAL = ["--set", "collect.perception=statistical", "--set", "collect.calibration_frames=300"]
# 20 re-splits for the rendered interval. The peers' grids are cut (evaluate draws one seed per
# peer whatever its grid, so the RBFN's scores -- the ones compared -- are the same bits), and no
# closed loop: neither is read here.
REPEATS = ["--set", "evaluate.repeats=20", "--set", "evaluate.peer_folds=2",
           "--set", "evaluate.knn_neighbours=[1]", "--set", "evaluate.closed_loop_trials=0"]


def _both(run_dir: Path, folder: Path) -> None:
    runs = folder / "runs"
    for name, kept in (("rendered", ("babble", "reach_model", "pointing", "headpose", "rbfn")),
                       ("statistical", ("babble", "reach_model", "pointing"))):
        (runs / name).mkdir(parents=True)
        for artifact in kept:
            for suffix in (".npz", ".yaml"):
                shutil.copy(run_dir / f"{artifact}{suffix}", runs / name)
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(folder)
        for name, stages, extra in (("rendered", ("evaluate",), []),
                                    ("statistical", ("collect-headpose", "train-rbfn", "evaluate"),
                                     STATISTICAL)):
            for stage in stages:
                common = ["--config", str(CI_CONFIG), "--run", name, "--quiet", *extra, *REPEATS]
                assert main([stage, *common]) == 0, (name, stage)


@pytest.fixture(scope="session")
def both(run_dir, tmp_path_factory):
    """The ci run's rendered collection and a statistical one on the same seed and reach model,
    each evaluated over 20 re-splits (built once for all workers, in a folder of its own)."""
    runs = shared_once(tmp_path_factory, "statistical", lambda folder: _both(run_dir, folder)) / "runs"
    return runs / "rendered", runs / "statistical"


def test_the_statistical_world_is_the_rendered_one_episode_for_episode(both):
    rendered, statistical = (HEADPOSE.load(run) for run in both)
    for key in ("intended_toy", "attended_toy", "toy_position_m", "delay_true_s", "complete_s",
                "true_head_pose"):
        np.testing.assert_array_equal(rendered.arrays[key], statistical.arrays[key])
    assert rendered.metrics["perception_mode"] == "rendered"
    assert statistical.metrics["perception_mode"] == "statistical"
    assert len(statistical.arrays["calibration_true_head_pose"]) == 300 * 5
    # Its head poses differ from the rendered ones by about the tracker's own error, no more.
    valid = rendered.arrays["sample_valid"] & statistical.arrays["sample_valid"]
    apart = angle_deg(rendered.arrays["head_pose"][valid], statistical.arrays["head_pose"][valid])
    assert np.median(apart) < 3 * rendered.metrics["headpose_error_deg_median"] + 0.5
    ratio = statistical.metrics["headpose_error_deg_rms"] / rendered.metrics["headpose_error_deg_rms"]
    assert 0.5 < ratio < 2.0


def test_every_protocol_in_statistical_mode_lies_in_the_rendered_interval(both):
    rendered, statistical = (EVALUATION.load(run).metrics for run in both)
    for protocol in evaluate.PROTOCOLS:
        key = f"{protocol}_accuracy"
        assert rendered[f"{key}_ci_low"] <= statistical[key] <= rendered[f"{key}_ci_high"], protocol
