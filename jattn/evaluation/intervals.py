"""95% intervals for accuracies."""

from __future__ import annotations

import numpy as np


def percentile_interval(values: np.ndarray) -> tuple[float, float]:
    """The central 95% of accuracies over repeated splits (NaN-free values)."""
    low, high = np.percentile(np.asarray(values, dtype=float), [2.5, 97.5])
    return float(low), float(high)


def wilson_interval(successes: int, trials: int) -> tuple[float, float]:
    """Wilson's 95% score interval for a binomial proportion (independent trials)."""
    if trials == 0:
        return float("nan"), float("nan")
    z = 1.959963984540054
    p = successes / trials
    centre = (p + z**2 / (2 * trials)) / (1 + z**2 / trials)
    half = z * np.sqrt(p * (1 - p) / trials + z**2 / (4 * trials**2)) / (1 + z**2 / trials)
    return float(centre - half), float(centre + half)


def t_interval(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean over the first axis (seeds) and its 95% Student-t interval; the mean alone (as both
    ends) below two rows."""
    from scipy.stats import t

    values = np.asarray(values, dtype=float)
    mean = values.mean(axis=0)
    if len(values) < 2:
        return mean, mean, mean
    half = t.ppf(0.975, len(values) - 1) * values.std(axis=0, ddof=1) / np.sqrt(len(values))
    return mean, mean - half, mean + half


SHARE_EDGE = 0.005  # a share of 0 or 1 is moved in by this to have a logit


def share_interval(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The mean over the first axis (seeds) of shares in [0, 1] (accuracies, success rates) and a
    95% interval that stays inside (0, 1): the Student-t interval of their logits, mapped back. A
    t-interval of the shares themselves leaves [0, 1] when they are few, spread or near an end."""
    from scipy.special import expit, logit

    values = np.asarray(values, dtype=float)
    _, low, high = t_interval(logit(np.clip(values, SHARE_EDGE, 1 - SHARE_EDGE)))
    return values.mean(axis=0), expit(low), expit(high)


def crossing(checkpoints: np.ndarray, curve: np.ndarray, level: float) -> float | None:
    """Where a learning curve first reaches ``level``: log-linear between checkpoints, the
    checkpoint itself when it is the first at or above; None if it never does."""
    above = np.flatnonzero(np.asarray(curve) >= level - 1e-12)
    if not len(above):
        return None
    k = int(above[0])
    if k == 0:
        return float(checkpoints[0])
    fraction = (level - curve[k - 1]) / (curve[k] - curve[k - 1])
    if fraction >= 1:  # no float residue from the logarithms
        return float(checkpoints[k])
    x0, x1 = np.log(checkpoints[k - 1]), np.log(checkpoints[k])
    return float(np.exp(x0 + fraction * (x1 - x0)))


def crossings(checkpoints: np.ndarray, curves: np.ndarray, level: float) -> np.ndarray:
    """``crossing`` for each seed's curve (rows of ``curves``): (seeds,), NaN where a seed's
    curve never reaches ``level`` within its checkpoints. ``checkpoints``: (C,) shared, or
    (seeds, C) when each seed counts its experience on its own axis (e.g. gaze events)."""
    curves = np.asarray(curves, dtype=float)
    axes = np.broadcast_to(np.asarray(checkpoints, dtype=float), curves.shape)
    found = [crossing(axis, curve, level) for axis, curve in zip(axes, curves, strict=True)]
    return np.array([np.nan if value is None else value for value in found])


def geometric_interval(values: np.ndarray) -> dict:
    """Geometric mean of positive per-seed values and its 95% Student-t interval on their
    logarithms (counts and factors are positive and skewed: a ratio's interval belongs on the
    log scale). Empty input gives None throughout; one value gives itself as both ends."""
    values = np.asarray(values, dtype=float)
    if not len(values):
        return {"mean": None, "low": None, "high": None}
    mean, low, high = t_interval(np.log(values))
    return {"mean": float(np.exp(mean)), "low": float(np.exp(low)), "high": float(np.exp(high))}


def level_summary(checkpoints: np.ndarray, curves: np.ndarray, level: float) -> dict:
    """Where each seed's curve reaches ``level``: the geometric mean and 95% interval over the
    seeds that reached it, how many did (``seeds_reached`` of ``seeds``) and the per-seed values
    (None: not within the budget, the last checkpoint)."""
    found = crossings(checkpoints, curves, level)
    reached = found[np.isfinite(found)]
    return {**geometric_interval(reached), "seeds_reached": int(len(reached)), "seeds": int(len(found)),
            "budget": float(np.min(np.asarray(checkpoints)[..., -1])),
            "per_seed": [None if not np.isfinite(value) else float(value) for value in found]}


def factor_summary(baseline: np.ndarray, active: np.ndarray, baseline_budget: float) -> dict:
    """How many times the baseline's experience the active learner's is, per seed, to a level:
    ``baseline`` and ``active`` (seeds,) are their crossings in the same unit (NaN: not reached).
    A seed where the active learner does not reach the level gives no factor; where only the
    baseline does not, its budget stands in and the factor is a lower bound ("more than").
    The geometric mean and 95% t-interval over the seeds with a factor; ``more_than`` when any
    of them is a lower bound; ``seeds_reached``: seeds where both reached it."""
    baseline, active = np.asarray(baseline, dtype=float), np.asarray(active, dtype=float)
    usable = np.isfinite(active)
    bounded = usable & ~np.isfinite(baseline)
    factors = np.where(np.isfinite(baseline), baseline, baseline_budget) / np.where(usable, active, 1.0)
    return {**geometric_interval(factors[usable]), "more_than": bool(bounded.any()),
            "seeds_reached": int(np.sum(usable & np.isfinite(baseline))), "seeds": int(len(active)),
            "active_seeds_reached": int(usable.sum()),
            "per_seed": [float(factor) if ok else None for factor, ok in zip(factors, usable, strict=True)]}
