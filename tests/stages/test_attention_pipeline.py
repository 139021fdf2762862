"""train-rbfn and evaluate on the ci pipeline's run (built once, in tests/stages/conftest.py)."""

import shutil

import numpy as np
import pytest

from jattn.artifacts.kinds import EVALUATION, HEADPOSE, RBFN, REACH_MODEL
from jattn.artifacts.rbfn import MIXED, training_rows
from jattn.cli import main
from jattn.config import load_config
from jattn.evaluation import closed_loop
from jattn.learning.attention import networks_from_arrays
from jattn.learning.rbfn import RBFNetworkRegressor
from jattn.stages import evaluate
from tests.conftest import CI_CONFIG
from tests.stages.conftest import CI


def test_rbfn_artifact_holds_a_network_per_subject_and_the_mixed_one(run_dir):
    rbfn = RBFN.load(run_dir)
    headpose = HEADPOSE.load(run_dir).arrays
    names = [str(n) for n in headpose["subject_names"]]
    assert list(rbfn.arrays["network_name"]) == [*names, MIXED]
    for k, name in enumerate(names):
        rows = training_rows(rbfn.arrays, name)
        assert np.all(headpose["subject"][rows] == k) and np.all(headpose["split"][rows] == 0)
    mixed = training_rows(rbfn.arrays, MIXED)
    assert len(mixed) == 10 and np.all(headpose["split"][mixed] == 0)
    networks = networks_from_arrays(rbfn.arrays)
    assert networks[names[0]].predict(headpose["head_pose"][:3]).shape == (3, 3)
    assert rbfn.arrays["cv_accuracy"].shape == (6, 3, 2)
    assert (run_dir / "figures" / "fig6.png").read_bytes()[:4] == b"\x89PNG"


def test_evaluation_metrics_agree_with_its_arrays_and_the_report_states_them(run_dir):
    result = EVALUATION.load(run_dir)
    arrays, metrics = result.arrays, result.metrics
    samples = HEADPOSE.load(run_dir).arrays
    assert arrays["accuracy_same_subject"].shape == (2, 4, 5)
    for protocol in evaluate.PROTOCOLS:
        key = f"{protocol}_accuracy"
        assert metrics[f"{key}_ci_low"] <= metrics[key] <= metrics[f"{key}_ci_high"]
    # The same-subject accuracy is the mean over repeats and subjects of the RBFN's column.
    assert metrics["same_subject_accuracy"] == pytest.approx(arrays["accuracy_same_subject"][:, 0].mean())
    # The mixed network's misclassifications are those of its recorded answers.
    rows = arrays["mixed_test_rows"]
    assert np.all(samples["split"][rows] == 1)
    wrong = arrays["mixed_predicted_toy"] != samples["intended_toy"][rows]
    assert metrics["mixed_misclassified"] == int(wrong.sum())
    # Closed loop: successes are trials whose selected toy is hers, for both networks.
    looked = arrays["loop_looked_at"]
    assert metrics["closed_loop_trials"] == len(looked) == 10
    assert metrics["closed_loop_success_rate"] == np.mean(arrays["loop_selected"] == looked)
    mixed_success = np.mean(arrays["loop_selected_mixed"] == looked)
    assert metrics["closed_loop_success_rate_mixed_network"] == mixed_success
    # The report states this run's numbers, not only the paper's.
    report = (run_dir / "report.md").read_text()
    same = f"{100 * metrics['same_subject_accuracy']:.1f}%"
    same = f"{100 * metrics['same_subject_accuracy']:.1f}%"
    assert f"| same-subject recognition (80/20) | 95.0% | {same}" in report
    assert f"{100 * metrics['closed_loop_success_rate_mixed_network']:.1f}%" in report
    assert "![Fig. 7" in report and "Bayes, true poses" in report
    assert (run_dir / "figures" / "fig7.png").read_bytes()[:4] == b"\x89PNG"


def test_train_rbfn_and_evaluate_give_the_same_bytes_again(own_run):
    again = own_run.parent / "again"
    shutil.copytree(own_run, again)
    for stage, name in (("train-rbfn", "rbfn"), ("evaluate", "evaluation")):
        assert main([stage, "--config", str(CI_CONFIG), "--run", "again", "--quiet"]) == 0
        assert (again / f"{name}.npz").read_bytes() == (own_run / f"{name}.npz").read_bytes()


def test_evaluate_refuses_a_subject_too_small_for_the_split(own_run, capsys):
    before = (own_run / "evaluation.npz").stat().st_mtime_ns
    assert main(["evaluate", *CI, "--set", "evaluate.same_subject_train=9"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "subject 'M' has 10 valid samples" in err[0]
    assert "collect.samples_per_subject" in err[0]
    assert (own_run / "evaluation.npz").stat().st_mtime_ns == before


def test_train_rbfn_refuses_a_mixed_set_larger_than_the_own_sets_allow(own_run, capsys):
    before = (own_run / "rbfn.npz").stat().st_mtime_ns
    assert main(["train-rbfn", *CI, "--set", "rbfn.mixed_train_samples=60"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "subject 'M' has 10 valid samples, fewer than its 12" in err[0]
    assert (own_run / "rbfn.npz").stat().st_mtime_ns == before


def test_evaluate_refuses_data_from_another_caregiver_model(own_run, capsys):
    assert main(["evaluate", *CI, "--set", "caregiver.turn_spread=0.2"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "another `caregiver` config section" in err[0]
    assert "jattn collect-headpose" in err[0]


@pytest.mark.parametrize("stage", ["train-rbfn", "evaluate"])
def test_stages_need_the_headpose_artifact(tmp_path, capsys, monkeypatch, stage):
    monkeypatch.chdir(tmp_path)
    assert main([stage, *CI]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "headpose.npz not found; run `jattn collect-headpose` first" in err[0]


def test_closed_loop_succeeds_every_time_with_a_noiseless_caregiver(run_dir):
    """Head share 1 (she turns her whole head onto the toy, no spread), in one movement, and a
    network that knows exactly where each toy is seen from her seat: only tracking -- the
    camera's noise, her sway -- can go wrong, and must not. (A P-style caregiver's two-step turn
    can pause long enough half-way for the settle rule to read her there: her behaviour, not
    the tracker's.)"""
    config = load_config(CI_CONFIG)
    arrays = dict(HEADPOSE.load(run_dir).arrays)
    arrays["subject_head_share"] = np.ones_like(arrays["subject_head_share"])
    arrays["subject_head_share_sd"] = np.zeros_like(arrays["subject_head_share_sd"])
    arrays["subject_style"] = np.full_like(arrays["subject_style"], "M")
    toys = arrays["toy_perceived_m"]
    rng = np.random.default_rng(0)
    networks, everyone = {}, []
    for k, name in enumerate(arrays["subject_names"]):
        looks = arrays["toy_true_m"] - arrays["subject_seat_m"][k]
        looks /= np.linalg.norm(looks, axis=1, keepdims=True)
        poses = np.repeat(looks, 8, axis=0) + rng.normal(0, 0.01, (8 * len(looks), 3))
        poses /= np.linalg.norm(poses, axis=1, keepdims=True)
        networks[str(name)] = RBFNetworkRegressor(spread=0.1, goal=1e-5).fit(poses, np.repeat(toys, 8, axis=0))
        everyone.append(poses)
    networks[MIXED] = RBFNetworkRegressor(spread=0.1, goal=1e-5).fit(
        np.concatenate(everyone), np.tile(np.repeat(toys, 8, axis=0), (len(everyone), 1)))
    model = REACH_MODEL.load(run_dir).arrays
    trials = closed_loop.run(config, arrays, networks, model, 3)
    assert len(trials) == 15
    assert all(trial.selected == trial.looked_at for trial in trials)
    assert all(trial.selected_mixed == trial.looked_at for trial in trials)  # seats a few cm apart
    assert all(trial.foveation_deg < 2.0 for trial in trials)
