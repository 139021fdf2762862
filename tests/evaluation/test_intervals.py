import numpy as np
import pytest
from scipy.stats import t

from jattn.evaluation.intervals import crossing, t_interval


def test_a_curve_crosses_a_level_log_linearly_between_checkpoints():
    checkpoints = np.array([10, 100, 1000])
    curve = np.array([0.2, 0.4, 0.8])
    assert crossing(checkpoints, curve, 0.6) == pytest.approx(np.sqrt(100 * 1000))  # halfway in log
    assert crossing(checkpoints, curve, 0.8) == 1000.0  # exactly the checkpoint, no residue
    assert crossing(checkpoints, curve, 0.1) == 10.0
    assert crossing(checkpoints, curve, 0.9) is None


def test_the_t_interval_is_over_the_first_axis_and_collapses_for_one_row():
    values = np.array([[0.5, 1.0], [0.7, 1.0], [0.9, 1.0]])
    mean, low, high = t_interval(values)
    half = t.ppf(0.975, 2) * 0.2 / np.sqrt(3)
    np.testing.assert_allclose([mean[0], low[0], high[0]], [0.7, 0.7 - half, 0.7 + half])
    assert low[1] == high[1] == 1.0
    one = t_interval(values[:1])
    assert np.array_equal(one[1], one[0]) and np.array_equal(one[2], one[0])


def test_each_seed_is_read_on_its_own_axis_and_a_seed_that_never_reaches_is_nan():
    from jattn.evaluation.intervals import crossings

    curves = np.array([[0.2, 0.8], [0.2, 0.4]])
    axes = np.array([[10, 1000], [20, 2000]])
    found = crossings(axes, curves, 0.5)
    assert found[0] == pytest.approx(100.0) and np.isnan(found[1])
    assert crossings(np.array([10, 1000]), curves, 0.5)[0] == pytest.approx(100.0)


def test_counts_and_factors_are_summarised_on_the_log_scale():
    from jattn.evaluation.intervals import geometric_interval

    summary = geometric_interval(np.array([10.0, 1000.0]))
    assert summary["mean"] == pytest.approx(100.0)
    half = t.ppf(0.975, 1) * np.std(np.log([10.0, 1000.0]), ddof=1) / np.sqrt(2)
    assert summary["low"] == pytest.approx(100 * np.exp(-half))
    assert geometric_interval(np.array([]))["mean"] is None


def test_a_factor_is_a_lower_bound_where_only_the_baseline_falls_short_and_absent_where_the_active_does():
    from jattn.evaluation.intervals import factor_summary

    record = factor_summary(np.array([1000.0, np.nan, 500.0]), np.array([10.0, 20.0, np.nan]), 4000.0)
    assert record["per_seed"] == [100.0, 200.0, None]
    assert record["more_than"] and record["seeds_reached"] == 1 and record["active_seeds_reached"] == 2
    assert record["mean"] == pytest.approx(np.sqrt(100.0 * 200.0))
    assert not factor_summary(np.array([30.0]), np.array([10.0]), 100.0)["more_than"]


def test_a_share_interval_stays_in_0_1_where_the_t_interval_leaves_it():
    from jattn.evaluation.intervals import share_interval

    # Few, spread shares near an end: the plain t-interval leaves [0, 1] on both sides.
    values = np.array([[0.99, 0.02], [0.60, 0.30], [1.00, 0.01]])
    _, t_low, t_high = t_interval(values)
    assert t_high[0] > 1 and t_low[1] < 0
    mean, low, high = share_interval(values)
    assert np.all((low > 0) & (low < high) & (high < 1))
    assert np.array_equal(mean, values.mean(axis=0))  # the mean is the shares' own
    assert np.all((low <= mean) & (mean <= high))


def test_a_sweeps_accuracy_interval_is_bounded_and_none_below_three_seeds():
    from jattn.sweep.results import interval, is_share

    assert is_share("evaluation.mixed_accuracy") and is_share("evaluation.closed_loop_success_rate")
    assert is_share("evaluation.mixed_accuracy__ray") and not is_share("evaluation.mixed_misclassified")
    assert not is_share("headpose.delay_mean_s")
    wide = interval([0.99, 0.55, 1.0], share=True)
    assert 0 < wide["ci_low"] < wide["ci_high"] < 1
    two = interval([0.565, 0.2], share=True)  # issue 39's "0.565 [-0.49, 1.62]" from two seeds
    assert two["n"] == 2 and two["ci_low"] is None and two["ci_high"] is None
    assert two["mean"] == pytest.approx(0.3825)
