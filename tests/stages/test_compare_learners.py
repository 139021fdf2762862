"""compare-learners at ci size: every learner's curves in both settings, the 2x2 control, the
units of the factors, the equal search (resumable), and bad parameters refused."""

import dataclasses
import shutil

import numpy as np
import pytest

from jattn.artifacts import kinds
from jattn.cli import main
from jattn.config import TunedConfig, load_config
from jattn.figures import learners_report
from jattn.race import registry, tuning
from jattn.race.control import CONTROLS
from jattn.race.experience import raced
from jattn.stages import compare_learners, tune_learners
from tests.conftest import CI_CONFIG
from tests.stages.conftest import CI

# Nico's statistical tracker calibrated on 50 frames per caregiver instead of the ci run's 200:
# what is tested is the race -- who is scored on what, processes, the search -- not the tracker.
RACE = [*CI, "--set", "collect.calibration_frames=50"]


def test_every_learner_of_the_race_is_tuned_by_its_name():
    assert set(tuning.SPACE) == {item.name for item in registry.LEARNERS}


def test_every_curve_is_scored_on_the_same_trials_and_processes_do_not_change_bytes(own_run):
    assert main(["compare-learners", *RACE, "--jobs", "1"]) == 0
    result = kinds.LEARNERS.load(own_run)
    arrays, metrics = result.arrays, result.metrics
    for learner, setting in raced():
        accuracy = arrays[f"accuracy_{learner}_{setting}"]
        assert accuracy.shape == (2, 2)  # seeds x checkpoints (configs/ci.yaml)
        assert np.all((accuracy >= 0) & (accuracy <= 1))
        # Scores are shares of the same 2 caregivers x 20 test trials.
        assert np.allclose(accuracy * 40, np.round(accuracy * 40))
        assert metrics[f"final_accuracy_{learner}_{setting}"]["mean"] == accuracy[:, -1].mean()
    for name in CONTROLS:
        assert arrays[f"control_{name}"].shape == (2, 2)
    assert metrics["budget_active_mixed"] == 10 and metrics["budget_rl_same"] == 500
    assert 2 < metrics["gaze_event_s_mean"] < 10  # latency + turn + dwell + back + pause
    assert 5 < metrics["point_s_mean"] < 20
    for unit in ("events", "time"):
        for setting in ("same", "mixed"):
            record = metrics[f"factor_{unit}_70_rl_{setting}"]
            assert set(record) >= {"factor", "at_least", "low", "high", "one_sided", "interval",
                                   "seeds_reached_baseline", "seeds_reached_active"}
            assert not record["interval"]  # two seeds: no interval
    assert (own_run / "figures" / "fig8.png").read_bytes()[:4] == b"\x89PNG"
    assert (own_run / "figures" / "fig8_control.png").read_bytes()[:4] == b"\x89PNG"
    one = (own_run / "learners.npz").read_bytes()
    assert main(["compare-learners", *RACE, "--jobs", "2"]) == 0
    assert (own_run / "learners.npz").read_bytes() == one


def test_an_unknown_learner_parameter_is_one_line(own_run, capsys):
    assert main(["compare-learners", *RACE, "--set", "learners.passive={hidden: 3}"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: learners.passive:") and "hidden" in err[0]


def _tuning_curves(tuned, name, setting):
    return tuned.arrays[f"curves_{name}_{setting}"]


def test_the_search_scores_every_learner_alike_and_its_defaults_reproduce_the_comparison(own_run):
    assert main(["tune-learners", *RACE, "--jobs", "2"]) == 0
    tuned = kinds.LEARNERS_TUNING.load(own_run)
    metrics = tuned.metrics
    # configs/ci.yaml: 2 rounds of 1 candidate after the defaults, seed 1000; every learner alike.
    assert {metrics[f"trials_{name}"] for name in tuning.LEARNERS} == {3}
    for name in tuning.LEARNERS:
        for setting in ("same", "mixed"):
            assert _tuning_curves(tuned, name, setting).shape[:2] == (3, 1)
        assert metrics[f"candidates_{name}"][0] == {}  # the module's defaults come first
        assert set(metrics[f"candidates_{name}"][1]) == set(tuning.SPACE[name])
        assert metrics[f"score_best_{name}"] == tuned.arrays[f"scores_{name}"].max()
        assert metrics[f"best_{name}"] == metrics[f"candidates_{name}"][metrics[f"best_candidate_{name}"]]
        assert set(metrics[f"best_on_edge_{name}"]) <= set(tuning.SPACE[name])
    assert "updates_per_block" in metrics["tuned_passive"]
    two = (own_run / "learners_tuning.npz").read_bytes()
    shutil.rmtree(own_run.parent / ".cache")  # scored again, in one process
    assert main(["tune-learners", *RACE, "--jobs", "1"]) == 0
    assert (own_run / "learners_tuning.npz").read_bytes() == two
    # The comparison on the tuning seed with the modules' defaults gives candidate 0's curves:
    # one world, one code path.
    defaults = [f"{section}.{name}={{}}" for name in tuning.LEARNERS for section in ("learners", "tuned")]
    (own_run.parent / "on-1000").mkdir(exist_ok=True)
    for name in ("babble.npz", "babble.yaml", "reach_model.npz", "reach_model.yaml"):
        shutil.copy(own_run / name, own_run.parent / "on-1000" / name)
    assert main(["compare-learners", *RACE, "--run", "on-1000", "--set", "learners.seeds=[1000]",
                 *[item for setting in defaults for item in ("--set", setting)]]) == 0
    compared = kinds.LEARNERS.load(own_run.parent / "on-1000").arrays
    for name in tuning.LEARNERS:
        key = registry.entry(name).artifact_key
        for setting in ("same", "mixed"):
            expected = _tuning_curves(tuned, name, setting)[0, 0]
            assert np.array_equal(compared[f"accuracy_{key}_{setting}"][0], expected)


def test_a_killed_search_resumes_where_it_stopped_with_the_same_artifact(own_run, monkeypatch):
    assert main(["tune-learners", *RACE, "--jobs", "1"]) == 0
    whole = (own_run / "learners_tuning.npz").read_bytes()
    shutil.rmtree(own_run.parent / ".cache")
    scored, real = [], tune_learners.curves

    def killed_after_five(*args):
        if len(scored) == 5:
            raise KeyboardInterrupt  # as a kill would stop it
        scored.append(args[0])
        return real(*args)

    monkeypatch.setattr(tune_learners, "curves", killed_after_five)
    with pytest.raises(KeyboardInterrupt):
        tune_learners.run(load_config(CI_CONFIG, ["collect.calibration_frames=50"]),
                          kinds.REACH_MODEL.load(own_run), jobs=1)
    assert len(list((own_run.parent / ".cache" / "tuning").glob("*.json"))) == 5
    monkeypatch.setattr(tune_learners, "curves", lambda *args: scored.append(args[0]) or real(*args))
    assert main(["tune-learners", *RACE, "--jobs", "1"]) == 0
    assert len(scored) == 4 * 3  # 4 learners x 3 candidates x 1 seed, each once
    assert (own_run / "learners_tuning.npz").read_bytes() == whole


def test_a_winner_at_an_end_of_the_ground_searched_is_flagged_unless_the_end_is_physical():
    ground = tuning.first_ranges("passive")
    low, high = ground["capture_deg"]
    assert tuning.on_edge("passive", {"capture_deg": low}, ground) == {"capture_deg": "flagged"}
    assert tuning.on_edge("passive", {"capture_deg": (low + high) / 2}, ground) == {}
    rates = ground["learning_rate"]
    assert tuning.on_edge("passive", {"learning_rate": rates[1] * 0.99}, ground) == {"learning_rate": "flagged"}
    assert tuning.on_edge("passive", {"learning_rate": np.sqrt(rates[0] * rates[1])}, ground) == {}
    rl = tuning.first_ranges("reinforcement")
    assert tuning.on_edge("reinforcement", {"learning_rate": 1.0}, rl) == {
        "learning_rate": tuning.SPACE["reinforcement"]["learning_rate"].why}  # a physical limit
    design = tuning.design("reinforcement", rl, 32, 1000, 0)
    assert len(design) == 32 and design == tuning.design("reinforcement", rl, 32, 1000, 0)
    assert all(isinstance(candidate["yaw_bins"], int) for candidate in design)


def test_a_later_round_reaches_past_a_non_physical_end_and_looks_closer_elsewhere():
    ranges = tuning.first_ranges("passive")
    best = {"rate_decay_updates": 1e7, "learning_rate": 0.3, "updates_per_block": 400}
    moved = tuning.next_ranges("passive", ranges, best)
    assert moved["rate_decay_updates"][1] > 1e7 and moved["rate_decay_updates"][0] < 1e7  # centred on it
    assert moved["updates_per_block"][1] == 400  # its compute cap: not crossed
    low, high = moved["learning_rate"]
    assert low > ranges["learning_rate"][0] and high < ranges["learning_rate"][1]  # halved around it
    assert np.isclose(np.sqrt(low * high), 0.3)
    assert moved["capture_deg"] == ranges["capture_deg"]  # the winner does not set it: kept
    rl = tuning.next_ranges("reinforcement", tuning.first_ranges("reinforcement"), {"learning_rate": 1.0})
    assert rl["learning_rate"][1] == 1.0  # clipped at the physical limit


def test_tuning_on_a_reported_seed_is_refused(own_run, capsys):
    assert main(["tune-learners", *CI, "--set", "tuning.seeds=[1, 1000]"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: tuning.seeds and learners.seeds share [1]")


def _synthetic() -> dict[str, np.ndarray]:
    """Three seeds of curves with known crossings (log-linear between two checkpoints)."""
    seeds = np.ones((3, 1))
    arrays = {"seeds": np.arange(3), "point_s": np.full(3, 10.0), "gaze_event_s": np.full(3, 5.0)}
    for setting in ("same", "mixed"):
        arrays[f"checkpoints_active_{setting}"] = np.array([10, 100])
        arrays[f"accuracy_active_{setting}"] = seeds * [0.5, 0.9]  # 60% at 10^1.25, 70% at 10^1.5
        arrays[f"checkpoints_passive_{setting}"] = np.array([1000, 10_000])
        arrays[f"accuracy_passive_{setting}"] = seeds * [0.5, 0.7]  # 60% at 10^3.5, never 80%
        arrays[f"checkpoints_rl_{setting}"] = arrays[f"checkpoints_bandit_{setting}"] = np.array([1000, 10_000])
        for key in ("rl", "bandit"):
            arrays[f"{key}_events_{setting}"] = seeds * [100, 1000]
            arrays[f"accuracy_{key}_{setting}"] = seeds * [0.6, 0.9]  # 60% at 100 events, 100 s
    arrays["accuracy_passive_fixed_mixed"] = seeds * [0.17, 0.17]
    for name in CONTROLS:
        arrays[f"control_{name}"] = seeds * [0.3, 0.6]
    return arrays


def _config():
    """The ci config at levels 60-80%, 120 babbling samples, and no tuning's winners."""
    config = load_config(CI_CONFIG)
    return dataclasses.replace(config, learners=dataclasses.replace(config.learners, levels=(0.6, 0.7, 0.8)),
                               babble=dataclasses.replace(config.babble, samples=120), tuned=TunedConfig())


def test_factors_are_ratios_of_medians_in_one_unit_at_a_time_and_a_censored_baseline_says_at_least():
    m = compare_learners._metrics(_synthetic(), _config())
    active_60 = 10 ** 1.25
    np.testing.assert_allclose(m["factor_events_60_passive_same"]["factor"], 10 ** 3.5 / active_60)
    # In her time: a passive event lasts 5 s, a point 10 s.
    np.testing.assert_allclose(m["factor_time_60_passive_same"]["factor"], 10 ** 3.5 * 5 / (active_60 * 10))
    np.testing.assert_allclose(m["factor_events_60_rl_mixed"]["factor"], 100 / active_60)
    np.testing.assert_allclose(m["factor_time_60_rl_mixed"]["factor"], 1000 * 0.1 / (active_60 * 10))
    np.testing.assert_allclose(m["factor_events_60_bandit_mixed"]["factor"], 100 / active_60)
    # The paper's units: time steps over points plus babbling samples.
    np.testing.assert_allclose(m["factor_paper_60_rl_mixed"]["factor"], 1000 / (active_60 + 120))
    bound = m["factor_events_80_passive_same"]
    assert bound["at_least"] and bound["one_sided"] and bound["high"] is None
    assert bound["seeds_reached_baseline"] == 0 and bound["seeds_reached_active"] == 3
    np.testing.assert_allclose(bound["factor"], 10_000 / 10 ** 1.75)  # the budget stands in
    assert m["events_to_80_passive_mixed"]["seeds_reached"] == 0
    assert m["events_to_80_passive_mixed"]["median"] is None  # beyond the budget, not the survivors'
    np.testing.assert_allclose(m["events_to_70_active_same"]["per_seed"], [10 ** 1.5] * 3)
    assert m["tuning"] == {"digest": None, "world_matches": False}
    config = _config()
    tuned = dataclasses.replace(config, tuned=TunedConfig(tuning="ab" * 32, world=tuning.world_digest(config)))
    record = compare_learners._metrics(_synthetic(), tuned)["tuning"]
    assert record == {"digest": "ab" * 32, "world_matches": True}


def _tuning_record() -> dict:
    tuned = {name: {key: {"scale": bound.scale, "first": [bound.low, bound.high],
                          "searched": [bound.low, bound.high], "physical": bound.why or None}
                    for key, bound in tuning.SPACE[name].items()} for name in tuning.LEARNERS}
    record = {"seeds": [1000, 1001, 1002, 1003], "rounds": 2, "candidates_per_round": 32, "edge": 0.05,
              "objective": "area under the curve",
              **{f"{kind}_{name}": value for name in tuning.LEARNERS
                 for kind, value in (("score_default", 0.5), ("score_best", 0.6), ("best_candidate", 3),
                                     ("best_on_edge", {}), ("trials", 65), ("tuned", tuned[name]),
                                     ("best", {}))}}
    record["best_passive"] = {"learning_rate": 0.2}
    record["best_on_edge_passive"] = {"learning_rate": "flagged"}
    return {"metrics": record}


def test_the_report_gives_each_factor_with_its_unit_interval_and_seeds():
    config = _config()
    learners = {"metrics": compare_learners._metrics(_synthetic(), config),
                "config": {"learners": {**config.section("learners")["learners"],
                                        "active_checkpoints": [10, 100], "active_same_checkpoints": [10, 100],
                                        "passive_checkpoints": [1000, 10000],
                                        "passive_same_checkpoints": [1000, 10000],
                                        "reinforcement_checkpoints": [1000, 10000],
                                        "reinforcement_same_checkpoints": [1000, 10000]}}}
    text = learners_report.section(learners, _tuning_record(), {})
    assert "| same | passive | 60% | 178 [178, 178] (3/3 baseline, 3/3 active) | 88.9 [88.9, 88.9]" in text
    assert "| same | passive | 80% | at least 178 [at least 178] (0/3 baseline, 3/3 active)" in text
    assert "more than 10,000 events (0/3)" in text
    assert "| passive | learning_rate | 0.03-3 (log) | 0.2 | **flagged** |" in text
    assert "at least 50" in text and "the modules' defaults: no tuning's winners" in text
    assert "contextual bandit" in text and "in the paper's units" in text
    learners["metrics"]["tuning"] = {"digest": "ab" * 32, "world_matches": False}
    assert "tuned on another world" in learners_report.section(learners, _tuning_record(), {})
    assert "Not measured in this run" in learners_report.section(None, None, {})
