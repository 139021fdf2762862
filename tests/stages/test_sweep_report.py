"""report.md's parts read from sweeps: the spread over seeds and the sensitivity section."""

import yaml

from jattn.artifacts.kinds import EVALUATION
from jattn.config import load_config
from jattn.execution import load_inputs
from jattn.figures import report, sweep_report
from jattn.registry import stage
from tests.conftest import CI_CONFIG


def _stats(mean, half=0.02):
    return {"n": 5, "mean": mean, "ci_low": mean - half, "ci_high": mean + half, "sd": half,
            "min": mean - 2 * half, "max": mean + 2 * half}


def _sensitivity():
    """An ambiguity axis along which same-subject falls through the paper's 95% and, at 8 deg,
    drops below mixed."""
    same = {0.0: 0.97, 3.0: 0.90, 8.0: 0.60}
    by_value = {str(v): {"evaluation.same_subject_accuracy": _stats(s),
                         "evaluation.cross_subject_accuracy": _stats(0.3),
                         "evaluation.mixed_accuracy": _stats(0.65),
                         "evaluation.closed_loop_success_rate": _stats(0.9),
                         "evaluation.closed_loop_success_rate_mixed_network": _stats(0.7)}
                for v, s in same.items()}
    return {"sweep": {"name": "caregiver", "source": "configs/sweeps/caregiver.yaml", "base_run": "ci",
                      "set": ["collect.extra_subjects=5", "evaluate.repeats=5"], "seeds": [0, 1, 2, 3, 4],
                      "axes": {"caregiver.ambiguity_deg": [0.0, 3.0, 8.0]},
                      "base_values": {"caregiver.ambiguity_deg": 3.0}},
            "git": {"commit": "abc1234def", "dirty": False},
            "over_seeds": {"caregiver.ambiguity_deg": by_value}}


def test_the_inverse_reading_interpolates_where_the_mean_meets_the_paper():
    paper = {"same_subject_accuracy": 0.95, "cross_subject_accuracy": 0.62, "mixed_accuracy": 0.85}
    text = sweep_report.sensitivity(_sensitivity(), paper)
    # 0.97 at 0 and 0.90 at 3: 0.95 at 3 * 0.02 / 0.07 = 0.857.
    assert "| caregiver.ambiguity_deg | at 0.857 | not within 0-8 (means 30.0%-30.0%) |" in text
    assert ("same-subject recognition beats mixed: fails at caregiver.ambiguity_deg = 8.0 (holds at 2 of 3"
            in text)
    assert "| **3.0** | 90.0% [88.0%, 92.0%] |" in text  # the base value in bold
    assert "`evaluate.repeats=5`" in text and "abc1234" in text


def test_a_sweep_enters_only_the_report_of_the_run_it_was_swept_around(tmp_path):
    # `make sensitivity CONFIG=configs/ci.yaml` sweeps into runs/ci-caregiver (the Makefile's SWEEP_PREFIX).
    (tmp_path / "ci-caregiver").mkdir()
    (tmp_path / "ci-caregiver" / "sweep.yaml").write_text(yaml.safe_dump(_sensitivity()))
    assert sweep_report.load(tmp_path, "caregiver", "ci")["sweep"]["base_run"] == "ci"
    assert sweep_report.load(tmp_path, "caregiver", "default") is None
    assert sweep_report.load(tmp_path, "seeds", "ci") is None  # not run
    (tmp_path / "caregiver").mkdir()  # the default run's folder, swept around another config: not read
    (tmp_path / "caregiver" / "sweep.yaml").write_text(yaml.safe_dump(_sensitivity()))
    assert sweep_report.load(tmp_path, "caregiver", "default") is None
    (tmp_path / "ci-caregiver" / "sweep.yaml").write_text("[unclosed")
    assert sweep_report.load(tmp_path, "caregiver", "ci") is None


def test_the_protocol_table_gains_the_spread_over_seeds(run_dir, tmp_path):
    config = load_config(CI_CONFIG)
    artifacts = load_inputs(stage("evaluate"), config, run_dir)
    artifacts["evaluation"] = EVALUATION.load(run_dir)
    seeds = {"sweep": {"name": "seeds", "source": "configs/sweeps/seeds.yaml", "base_run": "ci",
                       "seeds": [0, 1, 2, 3, 4]},
             "git": {"commit": "abc1234def", "dirty": True},
             "over_seeds": {"evaluation.same_subject_accuracy": _stats(0.85),
                            "headpose.delay_mean_s": _stats(2.08, 0.01)}}
    path = report.write(tmp_path, config, artifacts, report.load_paper(), seeds=seeds,
                        sensitivity=_sensitivity())
    text = path.read_text()
    assert "| 85.0% [83.0%, 87.0%] (81.0%-89.0%) |" in text
    assert "| 2.08 [2.07, 2.09] (2.06-2.10) |" in text
    assert "| cross-subject recognition | 62.0% |" in text and "not in the sweep |" in text
    assert "## What the invented caregiver parameters decide" in text
    alone = report.write(tmp_path, config, artifacts, report.load_paper()).read_text()
    assert "`make seeds`" in alone and "`make sensitivity`" in alone


def test_a_run_without_closed_loop_trials_says_so():
    # evaluate.closed_loop_trials may be 0 (the statistical-mode benchmark skips the loop):
    # its rates are then null, and the section says it was not run instead of failing.
    assert report._closed_loop({"closed_loop_trials": 0, "closed_loop_settle_s_median": None}) == (
        "## Closed-loop joint attention\n\nNot run (`evaluate.closed_loop_trials: 0`).")
