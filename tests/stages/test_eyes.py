"""eyes.read at ci size: her gaze read beside her head pose and scored, every protocol for each
network input, the moved-seat set; the paper's pipeline untouched when it is off."""

import shutil
from pathlib import Path

import numpy as np
import pytest

from jattn.artifacts.headpose import INPUTS, MOVED_SEAT, network_input
from jattn.artifacts.kinds import EVALUATION, HEADPOSE
from jattn.cli import main
from jattn.core.geometry import angle_deg
from tests.conftest import CI_CONFIG, shared_once

# Rendered, at ci size with a few more points each (some go unread) and fewer repeats, Bayes
# draws and closed-loop trials: every part runs, quickly.
EYES = ["--set", "eyes.read=true", "--set", "eyes.moved_seat_samples=4",
        "--set", "collect.samples_per_subject=14",
        "--set", "evaluate.same_subject_train=8", "--set", "evaluate.same_subject_test=2",
        "--set", "rbfn.mixed_train_samples=10", "--set", "evaluate.repeats=3",
        "--set", "evaluate.closed_loop_trials=2", "--set", "evaluate.bayes_draws=40",
        "--set", "evaluate.bayes_test_poses=60"]


def _eyes(run_dir: Path, folder: Path) -> None:
    run = folder / "runs" / "eyes"
    run.mkdir(parents=True)
    for artifact in ("babble", "reach_model", "pointing"):
        for suffix in (".npz", ".yaml"):
            shutil.copy(run_dir / f"{artifact}{suffix}", run)
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(folder)
        for stage in ("collect-headpose", "train-rbfn", "evaluate"):
            assert main([stage, "--config", str(CI_CONFIG), "--run", "eyes", "--quiet", *EYES]) == 0, stage


@pytest.fixture(scope="session")
def eyes_run(run_dir, tmp_path_factory) -> Path:
    return shared_once(tmp_path_factory, "eyes", lambda folder: _eyes(run_dir, folder)) / "runs" / "eyes"


def test_her_gaze_is_read_beside_her_head_and_scored_against_the_truth(eyes_run):
    headpose = HEADPOSE.load(eyes_run)
    arrays, gaze = headpose.arrays, headpose.metrics
    read = arrays["gaze_valid"]
    assert read.mean() > 0.7
    error = angle_deg(arrays["gaze_pose"][read], arrays["gaze_true"][read])
    assert np.sqrt(np.mean(error**2)) == pytest.approx(gaze["gaze_error_deg_rms"])
    assert gaze["gaze_error_deg_rms"] < 8.0  # a few degrees: ~1 foveal pixel is ~9 deg of eye rotation
    assert set(gaze["gaze_error_deg_rms_by_subject"]) == set(headpose.metrics["delay_mean_s_by_subject"])
    # Her eyes turn in her head by what her head leaves of each shift: L (share 0.35) far more than M (0.85).
    turned = gaze["eye_in_head_deg_median_by_subject"]
    assert turned["L"] > 3 * turned["M"]
    moved = arrays["split"] == MOVED_SEAT
    assert moved.sum() == 4 * 5
    shift = np.linalg.norm(arrays["subject_moved_seat_m"] - arrays["subject_seat_m"], axis=1)
    assert np.all((shift >= 0.1 - 1e-9) & (shift <= 0.3 + 1e-9))


def test_the_ray_input_lies_on_the_toys_plane_where_her_gaze_meets_it(eyes_run):
    arrays = HEADPOSE.load(eyes_run).arrays
    points = network_input(arrays, "ray")
    seen = np.all(np.isfinite(points), axis=1)
    assert seen.mean() > 0.7
    np.testing.assert_allclose(points[seen, 1], np.mean(arrays["toy_perceived_m"][:, 1]))
    along = (points[seen] - arrays["gaze_origin_m"][seen])
    np.testing.assert_allclose(along / np.linalg.norm(along, axis=1, keepdims=True), arrays["gaze_pose"][seen],
                               atol=1e-9)


def test_every_protocol_is_run_for_each_input(eyes_run):
    by_input = EVALUATION.load(eyes_run).metrics["by_input"]
    assert list(by_input) == list(INPUTS)
    for kind in INPUTS:
        for protocol in ("same_subject", "cross_subject", "mixed", "moved_seat", "closed_loop"):
            rbfn = by_input[kind][protocol]["rbfn"]
            assert 0 <= rbfn["ci_low"] <= rbfn["accuracy"] <= rbfn["ci_high"] <= 1, (kind, protocol)
        assert set(by_input[kind]["bayes"]) == {"same_subject", "cross_subject", "mixed"}


def test_eyes_read_needs_the_fixed_extraction(in_tmp, capsys):
    code = main(["collect-headpose", "--config", str(CI_CONFIG), "--set", "eyes.read=true",
                 "--set", "collect.extraction=learned"])
    assert code == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        f"error: {CI_CONFIG}: eyes.read reads her eyes around the fixed extraction frame: it needs "
        "collect.extraction: fixed"]
