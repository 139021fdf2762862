"""Where learning curves reach a level, as censored data: a seed whose curve does not reach the
level within its budget still counts -- it needs *more* than the budget -- so no summary is
taken over the seeds that arrived only (survivor bias).

- **Reading a crossing** (``crossing_of``): on the curve made monotone by isotonic regression
  (pool-adjacent-violators over the checkpoints, equal weights), then log-linear between
  checkpoints. A curve scored on a few hundred test trials wobbles by a few points near its
  plateau; its first touch of a level there is early by chance, and pooling the wobble moves it
  to where the curve as a whole passes the level.
- **Per level** (``level_summary``): the Kaplan-Meier estimate over seeds of the experience needed
  (``scipy.stats.ecdf`` on right-censored data; each censored seed at its own budget), its
  median and the median's 95% interval (the times at which the log-log pointwise band of the
  survival function holds 1/2: from where its lower edge falls to 1/2 to where its upper does).
  A median or an end beyond every budget is ``None`` with
  ``beyond_budget``. Below ``MIN_SEEDS`` seeds no interval is given: one or two seeds are an
  anecdote, not a spread.
- **A factor** (``factor_summary``): the baseline's median over the active learner's, with a 95%
  interval by bootstrap over seeds (both learners resampled together: they ran on the same
  courses). Where the baseline's median is beyond its budget the factor is a lower bound, with
  the budget in its place (``at_least``). Where that is so, or in more than 2.5% of the
  resamples, the interval is one-sided (``one_sided``): "at least" the bootstrap's lower 5%, no
  upper end. Where the active learner's median is beyond its budget there is no factor; in a
  resample where it is, its budget stands in (the factor is at most that: the low end errs low).
"""

from __future__ import annotations

import hashlib
import warnings

import numpy as np
from scipy.stats import CensoredData, ecdf
from sklearn.isotonic import IsotonicRegression

MIN_SEEDS = 3  # fewer seeds give no interval
BOOTSTRAP = 2000  # resamples of the seeds for a factor's interval


def monotone(curve: np.ndarray) -> np.ndarray:
    """The non-decreasing curve closest to ``curve`` in least squares (isotonic regression over
    the checkpoints' order)."""
    curve = np.asarray(curve, dtype=float)
    return IsotonicRegression().fit_transform(np.arange(len(curve)), curve)


def crossing_of(checkpoints: np.ndarray, curve: np.ndarray, level: float) -> float:
    """Where the monotone fit of ``curve`` first reaches ``level``: log-linear between checkpoints,
    the first checkpoint if it starts there; NaN if it never does (censored at the budget)."""
    smooth = monotone(curve)
    above = np.flatnonzero(smooth >= level - 1e-12)
    if not len(above):
        return float("nan")
    k = int(above[0])
    if k == 0:
        return float(checkpoints[0])
    fraction = (level - smooth[k - 1]) / (smooth[k] - smooth[k - 1])
    if fraction >= 1:
        return float(checkpoints[k])
    x0, x1 = np.log(checkpoints[k - 1]), np.log(checkpoints[k])
    return float(np.exp(x0 + fraction * (x1 - x0)))


def crossings_of(checkpoints: np.ndarray, curves: np.ndarray, level: float) -> tuple[np.ndarray, np.ndarray]:
    """Per seed (rows of ``curves``): its crossing (NaN: not within the budget) and its budget
    (the last checkpoint of its axis). ``checkpoints``: (C,) shared or (seeds, C)."""
    curves = np.asarray(curves, dtype=float)
    axes = np.broadcast_to(np.asarray(checkpoints, dtype=float), curves.shape)
    found = np.array([crossing_of(axis, curve, level) for axis, curve in zip(axes, curves, strict=True)])
    return found, axes[:, -1].copy()


def _median(times: np.ndarray, budgets: np.ndarray) -> float:
    """The Kaplan-Meier median: the first time its survival falls to 1/2 or below (inf: it does
    not within the data). The same as ``scipy.stats.ecdf``'s (tests), without its overhead:
    the bootstrap takes thousands."""
    reached = np.isfinite(times)
    events = np.sort(times[reached])
    censored = budgets[~reached]
    survival = 1.0
    for t in np.unique(events):
        at_risk = np.sum(events >= t) + np.sum(censored >= t)
        survival *= 1.0 - np.sum(events == t) / at_risk
        if survival <= 0.5 + 1e-12:
            return float(t)
    return float("inf")


def _finite(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def level_summary(times: np.ndarray, budgets: np.ndarray) -> dict:
    """The Kaplan-Meier summary of per-seed crossings ``times`` (NaN: censored at ``budgets``)."""
    times, budgets = np.asarray(times, dtype=float), np.asarray(budgets, dtype=float)
    median = _median(times, budgets)
    summary = {"median": _finite(median), "low": None, "high": None, "interval": False,
               "beyond_budget": not np.isfinite(median), "seeds_reached": int(np.isfinite(times).sum()),
               "seeds": int(len(times)), "budget": float(np.min(budgets)),
               "per_seed": [_finite(value) for value in times]}
    if len(times) >= MIN_SEEDS and np.isfinite(times).any():
        reached = np.isfinite(times)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a band at 0 or 1 has no log-log form: it is open there
            result = ecdf(CensoredData(uncensored=times[reached], right=budgets[~reached]))
            band = result.sf.confidence_interval(0.95, method="log-log")
        quantiles = result.sf.quantiles
        lower, upper = np.nan_to_num(band.low.probabilities, nan=0.0), np.nan_to_num(band.high.probabilities,
                                                                                        nan=1.0)
        # The times whose band holds 1/2: from where the lower band falls to it to where the upper does.
        low_at, high_at = np.flatnonzero(lower <= 0.5), np.flatnonzero(upper <= 0.5)
        summary.update(interval=True, low=float(quantiles[low_at[0]]) if len(low_at) else None,
                       high=float(quantiles[high_at[0]]) if len(high_at) else None)
    return summary


def _generator(*parts: object) -> np.random.Generator:
    """A bootstrap's own generator, from what it summarises (the same numbers, the same draws)."""
    digest = hashlib.sha256(repr(parts).encode()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], "little"))


def factor_summary(baseline: np.ndarray, baseline_budgets: np.ndarray, active: np.ndarray,
                   active_budgets: np.ndarray) -> dict:
    """How many times the active learner's experience the baseline needs to a level: the ratio of
    their Kaplan-Meier medians, per-seed crossings in the same unit (NaN: censored at the budget)."""
    baseline, active = np.asarray(baseline, dtype=float), np.asarray(active, dtype=float)
    baseline_budgets, active_budgets = np.asarray(baseline_budgets, float), np.asarray(active_budgets, float)
    seeds = len(active)
    top = _median(active, active_budgets)
    bottom = _median(baseline, baseline_budgets)
    summary = {"factor": None, "at_least": False, "low": None, "high": None, "interval": False,
               "one_sided": False,
               "seeds": seeds, "seeds_reached_baseline": int(np.isfinite(baseline).sum()),
               "seeds_reached_active": int(np.isfinite(active).sum())}
    if not np.isfinite(top):
        return summary  # the active learner's median is beyond its budget: no factor
    at_least = not np.isfinite(bottom)
    summary.update(factor=float((np.max(baseline_budgets) if at_least else bottom) / top), at_least=at_least)
    if seeds < MIN_SEEDS:
        return summary
    rng = _generator(baseline.tolist(), active.tolist())
    ratios, bounded = np.empty(BOOTSTRAP), np.zeros(BOOTSTRAP, dtype=bool)
    for draw in range(BOOTSTRAP):
        rows = rng.integers(seeds, size=seeds)
        top_b = _median(active[rows], active_budgets[rows])
        bottom_b = _median(baseline[rows], baseline_budgets[rows])
        if not np.isfinite(top_b):  # the active learner needs more than its budget: the factor is at
            top_b = np.max(active_budgets[rows])  # most the one with its budget in its place
        bounded[draw] = not np.isfinite(bottom_b)
        ratios[draw] = (np.max(baseline_budgets[rows]) if bounded[draw] else bottom_b) / top_b
    if at_least or bounded.mean() > 0.025:  # the upper end is beyond the budget: one-sided
        summary.update(one_sided=True, low=float(np.quantile(ratios, 0.05)), interval=True)
    else:
        low, high = np.quantile(ratios, [0.025, 0.975])
        summary.update(low=float(low), high=float(high), interval=True)
    return summary
