"""Crossings as censored data (evaluation/censored.py): the seeds that never arrive count, one or
two seeds give no interval, a censored baseline gives a one-sided "at least", and a wobble near
the plateau does not move a crossing early."""

import numpy as np
import pytest
from scipy.stats import CensoredData, ecdf

from jattn.evaluation import censored


@pytest.mark.parametrize("seed", range(6))
def test_the_kaplan_meier_median_is_scipys(seed):
    rng = np.random.default_rng(seed)
    times = np.exp(rng.normal(8, 1, 8))
    budgets = np.full(8, np.exp(8.5))
    times[times > budgets] = np.nan
    reached = np.isfinite(times)
    if not reached.any():
        return
    result = ecdf(CensoredData(uncensored=times[reached], right=budgets[~reached]))
    below = np.flatnonzero(result.sf.probabilities <= 0.5)
    expected = result.sf.quantiles[below[0]] if len(below) else np.inf
    assert censored._median(times, budgets) == pytest.approx(expected)


def test_the_seeds_that_never_arrive_count():
    budgets = np.full(8, 1000.0)
    times = np.array([100, 120, 150, np.nan, np.nan, np.nan, np.nan, np.nan])
    summary = censored.level_summary(times, budgets)
    # Three of eight arrived: the median is beyond the budget, not the survivors' 120.
    assert summary["median"] is None and summary["beyond_budget"]
    assert summary["seeds_reached"] == 3 and summary["seeds"] == 8
    half = censored.level_summary(np.array([100, 120, 150, 200, np.nan, np.nan, np.nan, np.nan]), budgets)
    assert half["median"] == 200 and half["high"] is None  # its upper end beyond the budget


def test_one_or_two_seeds_give_no_interval():
    for times in (np.array([236.0]), np.array([236.0, 300.0])):
        summary = censored.level_summary(times, np.full(len(times), 1000.0))
        assert not summary["interval"] and summary["low"] is None and summary["high"] is None
        factor = censored.factor_summary(times * 10, np.full(len(times), 1e4), times, np.full(len(times), 1e3))
        assert factor["factor"] == pytest.approx(10) and not factor["interval"]


def test_a_censored_baseline_gives_a_one_sided_lower_bound():
    active = np.array([10.0, 12, 9, 11, 14, 10, 13, 12])
    baseline = np.array([5e4, np.nan, np.nan, np.nan, np.nan, 8e4, np.nan, np.nan])
    factor = censored.factor_summary(baseline, np.full(8, 1e5), active, np.full(8, 500.0))
    assert factor["at_least"] and factor["one_sided"] and factor["high"] is None
    assert factor["factor"] == pytest.approx(1e5 / 11)  # the budget over the active median (its 4th of 8)
    assert 0 < factor["low"] <= factor["factor"]
    none = censored.factor_summary(baseline, np.full(8, 1e5), np.full(8, np.nan), np.full(8, 500.0))
    assert none["factor"] is None  # the active learner never arrived: no factor


def test_a_two_sided_factor_interval_covers_the_ratio_and_is_reproducible():
    rng = np.random.default_rng(0)
    active = np.exp(rng.normal(3, 0.3, 8))
    baseline = active * 20 * np.exp(rng.normal(0, 0.3, 8))
    first = censored.factor_summary(baseline, np.full(8, 1e6), active, np.full(8, 1e3))
    assert not first["at_least"] and not first["one_sided"]
    assert first["low"] < first["factor"] < first["high"] and 5 < first["factor"] < 80
    assert censored.factor_summary(baseline, np.full(8, 1e6), active, np.full(8, 1e3)) == first


def test_a_wobble_near_the_plateau_does_not_move_the_crossing_early():
    steps = np.array([10, 20, 50, 100, 200, 500])
    wobbly = np.array([0.5, 0.62, 0.78, 0.81, 0.79, 0.80])  # touches 0.8 once by chance at 100
    # The monotone fit pools 0.81, 0.79, 0.80 to 0.80: it reaches 0.8 there, not before.
    assert censored.crossing_of(steps, wobbly, 0.8) == pytest.approx(100)
    assert np.isnan(censored.crossing_of(steps, wobbly, 0.805))  # the raw curve's 0.81 does not count
    assert censored.crossing_of(steps, np.array([0.1, 0.3, 0.5, 0.7, 0.9, 0.95]), 0.6) == pytest.approx(
        np.exp((np.log(50) + np.log(100)) / 2))
