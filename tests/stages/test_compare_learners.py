"""compare-learners at ci size: the three learners' curves in both settings, the 2x2 control, the
units of the factors, the equal search, and bad parameters refused."""

import shutil

import numpy as np

from jattn.artifacts import kinds
from jattn.cli import main
from jattn.figures import learners_report
from jattn.race import registry
from jattn.race.control import CONTROLS
from jattn.race.experience import raced
from jattn.stages import compare_learners, tune_learners
from tests.stages.conftest import CI

# Nico's statistical tracker calibrated on 50 frames per caregiver instead of the ci run's 200:
# what is tested is the race -- who is scored on what, processes, the search -- not the tracker.
RACE = [*CI, "--set", "collect.calibration_frames=50"]


def test_every_learner_of_the_race_is_tuned_by_its_name():
    assert set(tune_learners.SPACE) == {item.name for item in registry.LEARNERS}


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
            assert set(record) >= {"mean", "low", "high", "more_than", "seeds_reached", "per_seed"}
    assert (own_run / "figures" / "fig8.png").read_bytes()[:4] == b"\x89PNG"
    assert (own_run / "figures" / "fig8_control.png").read_bytes()[:4] == b"\x89PNG"
    one = (own_run / "learners.npz").read_bytes()
    assert main(["compare-learners", *RACE, "--jobs", "2"]) == 0
    assert (own_run / "learners.npz").read_bytes() == one


def test_an_unknown_learner_parameter_is_one_line(own_run, capsys):
    assert main(["compare-learners", *RACE, "--set", "learners.passive={hidden: 3}"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: learners.passive:") and "hidden" in err[0]


def test_the_search_scores_every_learner_alike_and_its_defaults_reproduce_the_comparison(own_run):
    assert main(["tune-learners", *RACE, "--jobs", "2"]) == 0
    tuning = kinds.LEARNERS_TUNING.load(own_run)
    metrics = tuning.metrics
    for name in tune_learners.LEARNERS:
        curves = tuning.arrays[f"curves_{name}"]
        # configs/ci.yaml: one candidate per dimension (a power of two), after the defaults; seed 1000
        assert curves.shape[:2] == (1 + tune_learners.design_size(name, 1), 1)
        assert metrics[f"candidates_{name}"][0] == {}  # the module's defaults come first
        assert set(metrics[f"candidates_{name}"][1]) == set(tune_learners.SPACE[name])
        assert metrics[f"score_best_{name}"] == tuning.arrays[f"scores_{name}"].max()
        assert metrics[f"best_{name}"] == metrics[f"candidates_{name}"][metrics[f"best_candidate_{name}"]]
        assert set(metrics[f"best_on_edge_{name}"]) <= set(tune_learners.SPACE[name])
    two = (own_run / "learners_tuning.npz").read_bytes()
    assert main(["tune-learners", *RACE, "--jobs", "1"]) == 0
    assert (own_run / "learners_tuning.npz").read_bytes() == two
    # The comparison on the tuning seed with the modules' defaults gives candidate 0's curves:
    # one world, one code path.
    defaults = [f"learners.{name}={{}}" for name in tune_learners.LEARNERS]
    (own_run.parent / "on-1000").mkdir(exist_ok=True)
    for name in ("babble.npz", "babble.yaml", "reach_model.npz", "reach_model.yaml"):
        shutil.copy(own_run / name, own_run.parent / "on-1000" / name)
    assert main(["compare-learners", *RACE, "--run", "on-1000", "--set", "learners.seeds=[1000]",
                 *[item for setting in defaults for item in ("--set", setting)]]) == 0
    compared = kinds.LEARNERS.load(own_run.parent / "on-1000").arrays
    assert np.array_equal(compared["accuracy_active_mixed"][0], tuning.arrays["curves_active"][0, 0])
    assert np.array_equal(compared["accuracy_passive_mixed"][0], tuning.arrays["curves_passive"][0, 0])
    assert np.array_equal(compared["accuracy_rl_mixed"][0], tuning.arrays["curves_reinforcement"][0, 0])


def test_a_winner_at_the_end_of_its_range_is_flagged():
    low, high = tune_learners.SPACE["passive"]["capture_deg"][1:]
    assert tune_learners.on_edge("passive", {"capture_deg": low}) == ["capture_deg"]
    assert tune_learners.on_edge("passive", {"capture_deg": (low + high) / 2}) == []
    rates = tune_learners.SPACE["passive"]["learning_rate"]
    assert tune_learners.on_edge("passive", {"learning_rate": rates[2] * 0.99}) == ["learning_rate"]
    assert tune_learners.on_edge("passive", {"learning_rate": np.sqrt(rates[1] * rates[2])}) == []
    design = tune_learners.candidates("reinforcement", 8, 1000)
    assert len(design) == 1 + 32 and design == tune_learners.candidates("reinforcement", 8, 1000)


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
        arrays[f"checkpoints_rl_{setting}"] = np.array([1000, 10_000])
        arrays[f"rl_events_{setting}"] = seeds * [100, 1000]
        arrays[f"accuracy_rl_{setting}"] = seeds * [0.6, 0.9]  # 60% at 100 events, 100 s
    arrays["accuracy_passive_fixed_mixed"] = seeds * [0.17, 0.17]
    for name in CONTROLS:
        arrays[f"control_{name}"] = seeds * [0.3, 0.6]
    return arrays


def test_factors_are_per_seed_in_one_unit_at_a_time_and_bounds_say_more_than():
    m = compare_learners._metrics(_synthetic(), (0.6, 0.7, 0.8), 6, 120)
    active_60 = 10 ** 1.25
    np.testing.assert_allclose(m["factor_events_60_passive_same"]["mean"], 10 ** 3.5 / active_60)
    # In her time: a passive event lasts 5 s, a point 10 s.
    np.testing.assert_allclose(m["factor_time_60_passive_same"]["mean"], 10 ** 3.5 * 5 / (active_60 * 10))
    np.testing.assert_allclose(m["factor_events_60_rl_mixed"]["mean"], 100 / active_60)
    np.testing.assert_allclose(m["factor_time_60_rl_mixed"]["mean"], 1000 * 0.1 / (active_60 * 10))
    bound = m["factor_events_80_passive_same"]
    assert bound["more_than"] and bound["seeds_reached"] == 0 and bound["active_seeds_reached"] == 3
    np.testing.assert_allclose(bound["mean"], 10_000 / 10 ** 1.75)  # the budget stands in
    assert m["events_to_80_passive_mixed"]["seeds_reached"] == 0
    np.testing.assert_allclose(m["events_to_70_active_same"]["per_seed"], [10 ** 1.5] * 3)


def test_the_report_gives_each_factor_with_its_unit_interval_and_seeds():
    learners = {"metrics": compare_learners._metrics(_synthetic(), (0.6, 0.7, 0.8), 6, 120),
                "config": {"learners": {"people": "population", "active": {},
                                        "passive": {"learning_rate": 0.2}, "reinforcement": {},
                                        "active_checkpoints": [10, 100], "active_same_checkpoints": [10, 100],
                                        "passive_checkpoints": [1000, 10000],
                                        "passive_same_checkpoints": [1000, 10000],
                                        "reinforcement_checkpoints": [1000, 10000],
                                        "reinforcement_same_checkpoints": [1000, 10000]}}}
    tuned = {name: {key: list(bounds) for key, bounds in tune_learners.SPACE[name].items()}
             for name in tune_learners.LEARNERS}
    tuning = {"metrics": {"candidates_per_dimension": 8, "seeds": [1000, 1001], "setting": "mixed",
                          "edge": 0.05, "objective": "area under the curve",
                          **{f"{kind}_{name}": value for name in tune_learners.LEARNERS
                             for kind, value in (("score_default", 0.5), ("score_best", 0.6),
                                                 ("best_candidate", 3), ("best_on_edge", []),
                                                 ("candidates", [{}] * 17), ("tuned", tuned[name]))},
                          "best_active": {}, "best_passive": {"learning_rate": 0.2}, "best_reinforcement": {}}}
    tuning["metrics"]["best_on_edge_passive"] = ["learning_rate"]
    text = learners_report.section(learners, tuning, {})
    assert "| same | passive | 60% | 178 [178, 178] (3/3 both, 3 active) | 88.9 [88.9, 88.9]" in text
    assert "| same | passive | 80% | more than 178 [178, 178] (0/3 both, 3 active)" in text
    assert "not within 10,000 events (0/3)" in text
    assert "| passive | learning_rate | 0.03-3 (log) | 0.2 | **yes** |" in text
    assert "at least 50" in text and "The comparison ran with the search's winners." in text
    tuning["metrics"]["best_passive"] = {"learning_rate": 0.3}
    assert "differ from the search's winners" in learners_report.section(learners, tuning, {})
    assert "Not measured in this run" in learners_report.section(None, None, {})
