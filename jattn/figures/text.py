"""How the report writes a number and a mean with its 95% interval: one formatter for its sections."""

from __future__ import annotations

import math


def number(value: float, digits: int | None = None, thousands: bool = False) -> str:
    """``value`` with ``digits`` decimals (``thousands``: comma-grouped); ``digits=None``: two
    significant figures at least -- one decimal below 10, none from 10 on (5.3, 31)."""
    if digits is None:
        digits = 1 if value < 10 else 0
    return f"{value:{',' if thousands else ''}.{digits}f}"


def interval(summary: dict, *, scale: float = 1.0, digits: int | None = None, thousands: bool = False,
             unit: str = "", missing: str = "n/a") -> str:
    """``summary``'s ``mean`` [``low``, ``high``], each times ``scale`` and written as ``number``
    does, ``unit`` after the mean (``5.3 min [4.1, 6.8]``); ``missing`` when the mean is None;
    the mean alone when there is no interval (``low`` None: too few seeds for one)."""
    if summary["mean"] is None:
        return missing
    if summary.get("low") is None:
        return f"{number(scale * summary['mean'], digits, thousands)}{unit}"
    mean, low, high = (number(scale * summary[key], digits, thousands) for key in ("mean", "low", "high"))
    return f"{mean}{unit} [{low}, {high}]"


def percent(value: float | None) -> str:
    """A rate as a percentage with one decimal (``62.0%``); ``n/a`` for none (None, NaN)."""
    return "n/a" if value is None or not math.isfinite(value) else f"{100 * value:.1f}%"


def percent_interval(mean: float | None, low: float | None, high: float | None) -> str:
    """A rate with its interval, all as percentages: ``62.0% [55.1%, 68.3%]``."""
    return f"{percent(mean)} [{percent(low)}, {percent(high)}]"
