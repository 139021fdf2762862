"""The whole DAG on configs/ci.yaml, via the CLI: babble -> train-reach -> point -> reach-curve ->
collect-headpose -> train-rbfn -> evaluate."""

import re

import numpy as np
import pytest
from matplotlib.image import imread

from jattn.artifacts.kinds import HEADPOSE, POINTING, REACH_MODEL
from jattn.artifacts.pointing import FAR, REACHABLE, TOY
from jattn.artifacts.store import load_artifact
from jattn.cli import main
from jattn.core.geometry import angles_from_ray_deg
from jattn.world.subjects import observed_toy
from tests.conftest import CI_CONFIG
from tests.stages.conftest import CI


def test_forward_model_artifact(run_dir):
    model = REACH_MODEL.load(run_dir)
    metrics = model.metrics
    assert metrics["model_family"] in {"rbf", "mlp"}
    assert metrics["jacobian_rel_error"] <= 1e-4
    table = model.arrays["cv_table"]
    assert table[0, 3] == table[:, 3].min()  # the chosen candidate has the lowest CV error
    assert metrics["cv_rmse_mm"] == pytest.approx(table[0, 3])


def test_pointing_artifact_agrees_with_its_own_geometry(run_dir):
    result = POINTING.load(run_dir)
    arrays, metrics = result.arrays, result.metrics
    starts = arrays["trajectory_start"]
    assert starts[-1] == len(arrays["trajectory_joint_angles"]) == len(arrays["trajectory_seen"])
    assert set(np.unique(arrays["kind"])) == {REACHABLE, TOY, FAR}
    # Recomputed from the recorded true shoulder, hand and target: the pointing error is the
    # angle at the shoulder between hand and target, the toy read is the one nearest the ray.
    shoulder, hand, target = arrays["true_shoulder_m"], arrays["true_hand_m"], arrays["target_m"]
    recomputed = np.array([angles_from_ray_deg(s, h, t[None])[0]
                           for s, h, t in zip(shoulder, hand, target, strict=True)])
    np.testing.assert_allclose(arrays["pointing_error_deg"], recomputed, atol=1e-9)
    toys = arrays["kind"] == TOY
    read = [observed_toy(s, h, arrays["toy_true_m"]) for s, h in zip(shoulder[toys], hand[toys], strict=True)]
    np.testing.assert_array_equal(arrays["picked_toy"][toys], read)
    closed = toys & (arrays["feedback"] == 1)
    assert metrics["pointing_toy_accuracy"] == np.mean(arrays["picked_toy"][closed] == arrays["toy"][closed])
    pointing = (arrays["kind"] != REACHABLE) & (arrays["feedback"] == 1)
    assert metrics["pointing_error_deg_median"] == np.median(recomputed[pointing])
    far = arrays["kind"] != REACHABLE
    assert metrics["elbow_cut_rate_far"] == pytest.approx(np.mean(arrays["elbow_cut_tick"][far] >= 0))
    for name in ("LL", "M", "RR", "L", "R", "B", ""):
        image = imread(run_dir / "figures" / f"fig2{'_' + name if name else ''}.png")
        assert image.ndim == 3 and min(image.shape[:2]) > 100 and image.std() > 0  # a picture, not blank


def test_reach_curve(run_dir):
    curve = load_artifact(run_dir, "reach_curve", "jattn.reach_curve/1")
    assert curve.arrays["fk_error_mm_median"].shape == (1, 2)
    assert (run_dir / "figures" / "reach_curve.png").read_bytes()[:4] == b"\x89PNG"


def test_point_at_a_given_target(own_run, capsys):
    # The given target is attempted after the config's own: one reachable target and no far ones
    # before it (the toys stay: they are the world's).
    fewer = ["--set", "point.reachable_targets=1", "--set", "point.far_targets=0"]
    assert main(["point", "--config", str(CI_CONFIG), *fewer, "--target", "0.1,0.2,0.6"]) == 0
    lines = [line for line in capsys.readouterr().out.splitlines() if line.startswith("target [0.1, 0.2, 0.6]")]
    assert [line.split(": ")[1].split(",")[0] for line in lines] == ["visual feedback", "model only"]
    assert all(re.search(r"pointing \d+\.\d deg off, elbow cut (yes|no)$", line) for line in lines)


@pytest.mark.parametrize("text", ["nan,0,0.5", "0.1,0.2", "a,b,c", "inf,0,0"])
def test_bad_target_exits_2_and_writes_nothing(own_run, capsys, text):
    before = (own_run / "pointing.npz").stat().st_mtime_ns
    assert main(["point", *CI, "--target", text]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --target")
    assert (own_run / "pointing.npz").stat().st_mtime_ns == before


def test_stages_refuse_missing_and_stale_inputs(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["train-reach", *CI]) == 2
    assert "babble.npz not found; run `jattn babble` first" in capsys.readouterr().err
    assert main(["point", *CI]) == 2
    assert "reach_model.npz not found; run `jattn train-reach` first" in capsys.readouterr().err
    assert main(["babble", *CI, "--samples", "12"]) == 0
    assert main(["train-reach", *CI]) == 0
    assert main(["babble", *CI, "--samples", "12", "--seed", "99"]) == 0  # babble changed
    capsys.readouterr()
    assert main(["point", *CI]) == 2
    err = capsys.readouterr().err
    assert "reach_model.npz is stale: babble.npz changed" in err and "jattn train-reach" in err
    assert not (tmp_path / "runs" / "ci" / "pointing.npz").exists()
    # A model learned in another world (here: a higher table) is refused too.
    assert main(["train-reach", *CI, "--set", "world.table.top_y_m=0.3"]) == 2
    assert "another `world` config section" in capsys.readouterr().err


def test_headpose_artifact_and_figures(run_dir):
    result = HEADPOSE.load(run_dir)
    arrays, metrics = result.arrays, result.metrics
    episodes = len(arrays["subject"])
    assert episodes == 5 * 10 + 10  # 10 per subject + the 10-sample mixed test set, 5 subjects
    assert np.bincount(arrays["split"]).tolist() == [50, 10]
    valid = arrays["sample_valid"]
    np.testing.assert_allclose(np.linalg.norm(arrays["head_pose"][valid], axis=1), 1.0, atol=1e-9)
    assert metrics["samples"] == int(valid.sum())
    assert metrics["headpose_error_deg_rms"] < 3.0
    starts = arrays["frame_start"]
    assert starts[-1] == len(arrays["times_s"]) == len(arrays["tracked_head_pose"])
    noise = np.mean(arrays["intended_toy"][valid] != arrays["attended_toy"][valid])
    assert metrics["label_noise_rate"] == pytest.approx(noise)
    # People's head turns: short and fast (the main sequence), whatever the delay.
    assert metrics["head_turn_s_median"] == pytest.approx(np.median(arrays["head_turn_s"]))
    assert metrics["head_turn_s_median"] < 1.0 and metrics["head_peak_speed_deg_s_median"] > 20
    # Each episode's toy position is Nico's own stereo record, a few mm off the truth.
    recorded = arrays["toy_position_m"] - arrays["toy_true_m"][arrays["intended_toy"]]
    error_mm = np.linalg.norm(recorded, axis=1) * 1000
    assert metrics["toy_position_error_mm_median"] == pytest.approx(np.median(error_mm))
    assert 0 < metrics["toy_position_error_mm_median"] < 10
    for name in ("fig4.png", "fig5.png"):
        assert (run_dir / "figures" / name).read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(("args", "expect"), [
    (["--subjects", "M,Zed"], "--subjects: unknown subject 'Zed'"),
    (["--delay", "-1"], "--delay '-1'"),
    (["--delay", "soon"], "--delay 'soon'"),
])
def test_collect_headpose_bad_input(own_run, capsys, args, expect):
    before = (own_run / "headpose.npz").stat().st_mtime_ns
    assert main(["collect-headpose", *CI, *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and expect in err[0]
    assert (own_run / "headpose.npz").stat().st_mtime_ns == before


def test_collect_headpose_needs_the_pointing_artifact(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["collect-headpose", *CI]) == 2
    assert "pointing.npz not found; run `jattn point` first" in capsys.readouterr().err


def test_train_reach_refuses_a_single_babbling_sample(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["babble", *CI, "--samples", "1"]) == 0
    capsys.readouterr()
    assert main(["train-reach", *CI]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "babble.npz has 1 sample" in err[0]
    assert not (tmp_path / "runs" / "ci" / "reach_model.npz").exists()


def test_train_reach_warns_when_babbling_never_stretched_the_arm(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    bent = ["--set", "babble.joint_ranges.elbow_flexion_deg=[40,110]", "--samples", "20"]
    assert main(["babble", *CI, *bent]) == 0
    capsys.readouterr()
    assert main(["train-reach", *CI, *bent[:2]]) == 0
    warnings = [line for line in capsys.readouterr().err.splitlines() if line.startswith("warning: ")]
    assert warnings and all(line.startswith("warning: babble.npz is too poor to point from: ")
                            for line in warnings)
    assert any("only 0 of its poses have the elbow near straight" in line for line in warnings)
    metrics = REACH_MODEL.load(tmp_path / "runs" / "ci").metrics
    assert metrics["pointing_support"] == "poor" and metrics["extended_samples"] == 0


def test_draw_redraws_a_stages_figures_from_its_artifacts(own_run, capsys):
    figure = own_run / "figures" / "fig2.png"
    before, stamp = figure.read_bytes(), (own_run / "pointing.npz").stat().st_mtime_ns
    figure.unlink()
    assert main(["draw", "point", *CI]) == 0
    assert figure.read_bytes() == before  # the same picture, from the same artifact
    assert (own_run / "pointing.npz").stat().st_mtime_ns == stamp  # and nothing recomputed
    assert main(["draw", "babble", *CI]) == 2
    assert "draw 'babble': no such stage with figures" in capsys.readouterr().err
