"""active and collect-headpose's toy choice at ci size."""

import shutil

import numpy as np

from jattn.artifacts.kinds import ACTIVE, HEADPOSE
from jattn.cli import main
from jattn.stages import active
from tests.stages.conftest import CI


def test_the_policies_are_scored_on_the_same_trials_and_the_stop_is_recorded(own_run):
    # Nico's statistical tracker calibrated on 50 frames per caregiver (the ci run's: 200): the
    # policies, their scoring and the stop are tested here, not the tracker.
    assert main(["active", *CI, "--set", "collect.calibration_frames=50"]) == 0
    result = ACTIVE.load(own_run)
    arrays, metrics = result.arrays, result.metrics
    # configs/ci.yaml: seed 0, uniform and margin, 12 points per caregiver, checkpoints 6 and 12.
    assert arrays["same_uniform"].shape == (1, 5, 2) and arrays["mixed_margin"].shape == (1, 2)
    assert arrays["labels_margin"].shape == (1, 5, 12)
    # Margin points at every toy once first (the warm-up), then where it is least sure.
    assert all(sorted(row[:6]) == list(range(6)) for row in arrays["labels_margin"][0])
    for policy in ("uniform", "margin"):
        same = arrays[f"same_{policy}"]
        assert np.allclose(same * 10, np.round(same * 10))  # shares of her 10 held-out trials
        assert metrics[f"same_at_budget_{policy}"] == same[:, :, -1].mean()
        stops = arrays[f"stop_samples_{policy}"]
        assert np.all((stops >= 2) & (stops <= 12))
        assert metrics[f"stop_samples_median_{policy}"] == np.median(stops)
        assert sum(metrics[f"stop_reasons_{policy}"].values()) == 5
        assert arrays[f"think_ms_{policy}"].shape == (1, 5, 11)
        lengths = arrays[f"point_s_{policy}"]  # every point's episode, s of her time
        assert lengths.shape == (1, 5, 12) and np.all(lengths > 5)
        assert metrics[f"point_s_mean_{policy}"] == lengths.mean()
    # configs/ci.yaml: levels 0.4 and 0.5 in both settings; crossings per seed.
    for setting in ("same", "mixed"):
        assert metrics[f"levels_{setting}"] == [0.4, 0.5]
        for level in ("40", "50"):
            uniform = metrics[f"points_to_{level}_{setting}_uniform"]
            for policy in ("uniform", "margin"):
                name = f"{level}_{setting}_{policy}"
                points, minutes = metrics[f"points_to_{name}"], metrics[f"minutes_to_{name}"]
                factor = metrics[f"factor_{name}"]
                assert set(points) == {"mean", "low", "high", "seeds_reached", "seeds", "budget", "per_seed"}
                assert points["seeds"] == 1 and points["budget"] == 12 and len(points["per_seed"]) == 1
                assert points["seeds_reached"] == (points["per_seed"][0] is not None)
                if points["seeds_reached"]:
                    assert 6 <= points["mean"] <= 12 and points["low"] == points["mean"] == points["high"]
                    assert np.isclose(minutes["mean"], points["mean"] * metrics[f"point_s_mean_{policy}"] / 60)
                assert {"more_than", "active_seeds_reached"} <= set(factor) and factor["seeds"] == 1
                if points["seeds_reached"] and uniform["seeds_reached"]:
                    assert np.isclose(factor["mean"], uniform["mean"] / points["mean"])
    assert not any(key.startswith("samples_to_uniform") for key in metrics)  # the plateau reading is gone
    assert (own_run / "figures" / "active_curve.png").read_bytes()[:4] == b"\x89PNG"


def test_collect_headpose_chooses_toys_and_stops_by_its_estimate(own_run, tmp_path):
    chosen = own_run.parent / "chosen"
    chosen.mkdir(exist_ok=True)
    for name in ("babble", "reach_model", "pointing"):
        for suffix in (".npz", ".yaml"):
            shutil.copy(own_run / f"{name}{suffix}", chosen / f"{name}{suffix}")
    # Two of the ci run's five caregivers, of two styles, each chosen for and stopped on her own;
    # a mixed test set of 2 (the ci run's: 10).
    assert main(["collect-headpose", *CI, "--run", "chosen", "--subjects", "M,P",
                 "--set", "collect.toy_choice=balanced", "--set", "collect.stop=estimate",
                 "--set", "collect.choice.min_samples=6", "--set", "collect.choice.patience=2",
                 "--set", "collect.mixed_test_samples=2"]) == 0
    result = HEADPOSE.load(chosen)
    record = result.metrics["toy_choice"]
    assert record["policy"] == "balanced" and record["stop"] == "estimate"
    assert list(record["subjects"]) == ["M", "P"]
    split, subject = result.arrays["split"], result.arrays["subject"]
    for index, (name, one) in enumerate(record["subjects"].items()):
        own = np.sum((split == 0) & (subject == index))
        assert own == one["samples"] <= 10 and one["reason"] in ("target", "no gain", "budget"), name
    assert np.sum(split == 1) == 2  # the mixed test set is never chosen or cut


def test_a_policy_with_a_learned_extraction_is_refused(own_run, capsys):
    assert main(["collect-headpose", *CI, "--set", "collect.toy_choice=margin",
                 "--set", "collect.extraction=learned"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "collect.toy_choice and collect.stop" in err[0] and "extraction: fixed" in err[0]


def _hand_made(curves: dict[str, list[list[float]]]) -> dict[str, np.ndarray]:
    """``_metrics``'s arrays for two seeds at checkpoints 10 and 100: per "setting_policy" one
    curve per seed (same-subject: each of two caregivers alike); every point lasts 12 s."""
    arrays = {"seeds": np.array([0, 1]), "checkpoints": np.array([10, 100])}
    for key, rows in curves.items():
        rows = np.array(rows)
        arrays[key] = np.stack([rows, rows], axis=1) if key.startswith("same_") else rows
    for policy in ("uniform", "margin"):
        arrays.update({f"stop_samples_{policy}": np.full((2, 2), 20),
                       f"stop_reason_{policy}": np.zeros((2, 2)),
                       f"stop_estimate_{policy}": np.full((2, 2), 0.9),
                       f"stop_true_{policy}": np.full((2, 2), 0.8),
                       f"think_ms_{policy}": np.full((2, 2, 99), 5.0),
                       f"point_s_{policy}": np.full((2, 2, 100), 12.0)})
    return arrays


def test_levels_are_read_per_seed_not_on_the_mean_curve():
    from jattn.config import ActiveConfig
    from jattn.evaluation.intervals import crossing

    settings = ActiveConfig(seeds=(0, 1), policies=("uniform", "margin"), budget=100, checkpoints=(10, 100),
                            levels_same=(0.7,), levels_mixed=(0.7,))
    arrays = _hand_made({
        # Same-subject: uniform reaches 0.7 on seed 0 only, margin on both at its first checkpoint.
        "same_uniform": [[0.5, 0.9], [0.5, 0.6]], "same_margin": [[0.8, 0.9], [0.7, 0.8]],
        # Mixed: uniform reaches it on both seeds, margin on seed 1 only.
        "mixed_uniform": [[0.8, 0.9], [0.5, 0.9]], "mixed_margin": [[0.5, 0.6], [0.8, 0.9]]})
    metrics = active._metrics(arrays, settings)
    uniform = metrics["points_to_70_same_uniform"]
    # The mean curve (0.5, 0.75) crosses 0.7 at 10^1.8 = 63 points, as if every seed had; per
    # seed, one crosses halfway in log points (10^1.5 = 31.6) and the other not within 100.
    assert np.isclose(crossing(arrays["checkpoints"], [0.5, 0.75], 0.7), 10**1.8)
    assert uniform["seeds_reached"] == 1 and uniform["seeds"] == 2 and uniform["per_seed"][1] is None
    assert np.isclose(uniform["per_seed"][0], 10**1.5) and np.isclose(uniform["mean"], 10**1.5)
    minutes = metrics["minutes_to_70_same_uniform"]
    assert np.isclose(minutes["per_seed"][0], 10**1.5 * 12 / 60) and minutes["per_seed"][1] is None
    assert metrics["points_to_70_same_margin"]["per_seed"] == [10.0, 10.0]
    # Margin's saving: 31.6 / 10 on seed 0; on seed 1 uniform's budget stands in: more than 100 / 10.
    factor = metrics["factor_70_same_margin"]
    assert np.allclose(factor["per_seed"], [10**0.5, 10.0]) and factor["more_than"]
    assert factor["seeds_reached"] == 1 and factor["active_seeds_reached"] == 2
    assert np.isclose(factor["mean"], np.sqrt(10**0.5 * 10.0))  # geometric, over both seeds
    assert factor["low"] < factor["mean"] < factor["high"]
    # Where margin does not reach the level, that seed has no factor (and no bound).
    factor = metrics["factor_70_mixed_margin"]
    assert factor["per_seed"][0] is None and np.isclose(factor["per_seed"][1], 10**1.5 / 10)
    assert not factor["more_than"] and factor["active_seeds_reached"] == 1
    assert metrics["factor_70_mixed_uniform"]["per_seed"] == [1.0, 1.0]
    assert metrics["point_s_mean"] == 12.0 and metrics["warnings"] == []
    assert metrics["uniform_same_at_budget"] == 0.75
    # A level at or above uniform's accuracy at the budget is flagged: it would be read on the plateau.
    high = active._metrics(arrays, ActiveConfig(seeds=(0, 1), policies=("uniform", "margin"), budget=100,
                                                checkpoints=(10, 100), levels_same=(0.8,), levels_mixed=(0.7,)))
    assert len(high["warnings"]) == 1 and "levels_same 0.8" in high["warnings"][0]


def _level_metrics(level: str, setting: str, policy: str, per_seed: list, factor: list,
                   more_than: bool) -> dict:
    """The three summaries of one level, setting and policy, as ``_metrics`` writes them."""
    reached = [value for value in per_seed if value is not None]
    mean = float(np.exp(np.mean(np.log(reached)))) if reached else None
    summary = {"mean": mean, "low": mean and mean / 2, "high": mean and mean * 2, "seeds_reached": len(reached),
               "seeds": len(per_seed), "budget": 100.0, "per_seed": per_seed}
    ratios = [value for value in factor if value is not None]
    ratio = float(np.exp(np.mean(np.log(ratios)))) if ratios else None
    return {f"points_to_{level}_{setting}_{policy}": summary,
            f"minutes_to_{level}_{setting}_{policy}": {**summary, "mean": mean and mean * 0.2,
                                                       "low": mean and mean * 0.1, "high": mean and mean * 0.4},
            f"factor_{level}_{setting}_{policy}": {"mean": ratio, "low": ratio and ratio / 2,
                                                   "high": ratio and ratio * 2, "more_than": more_than,
                                                   "seeds_reached": len(ratios), "seeds": len(factor),
                                                   "active_seeds_reached": len(ratios), "per_seed": factor}}


def test_the_report_section_reads_the_policies_and_the_stops():
    from jattn.figures import active_report

    metrics = {"seeds": 2, "budget": 100, "uniform_same_at_budget": 0.8, "uniform_mixed_at_budget": 0.7,
               "levels_same": [0.7], "levels_mixed": [0.6], "point_s_mean": 10.8}
    for policy in ("uniform", "margin"):
        metrics.update({f"same_at_budget_{policy}": 0.8, f"mixed_at_budget_{policy}": 0.7,
                        f"stop_samples_median_{policy}": 40.0, f"stop_estimated_accuracy_median_{policy}": 0.9,
                        f"stop_true_accuracy_median_{policy}": 0.75,
                        f"stop_reasons_{policy}": {"target": 20, "no gain": 3, "budget": 2},
                        f"think_ms_median_{policy}": 12.0, f"think_ms_max_{policy}": 300.0})
    metrics.update(_level_metrics("70", "same", "uniform", [40.0, None], [1.0, None], False))
    metrics.update(_level_metrics("70", "same", "margin", [10.0, 10.0], [4.0, 10.0], True))
    metrics.update(_level_metrics("60", "mixed", "uniform", [None, None], [None, None], False))
    metrics.update(_level_metrics("60", "mixed", "margin", [None, None], [None, None], False))
    text = active_report.section({"metrics": metrics})
    assert "| uniform | 40 [20, 80], 1/2 | 8.0 min [4.0, 16] | — (the reference) |" in text
    assert "| margin | 10 [5.0, 20], 2/2 | 2.0 min [1.0, 4.0] | more than 6.32× [3.16, 12.65], 2/2 |" in text
    assert "| margin | not within 100 (0/2) | — | n/a (0/2) |" in text
    assert "| uniform | 80.0% | 70.0% | 40 | 90.0% | 75.0% | 20 / 3 / 2 | 12 / 300 ms |" in text
    assert "to match uniform" not in text
    assert "below uniform's plateau" in text and "95% t-interval over the seeds" in text
    assert "`make active` measures it" in active_report.section(None)
    assert "older `jattn active`" in active_report.section({"metrics": {"seeds": 5, "budget": 100}})
