"""How the report writes a number and a mean with its 95% interval: one formatter for its sections."""

from __future__ import annotations


def number(value: float, digits: int | None = None, thousands: bool = False) -> str:
    """``value`` with ``digits`` decimals (``thousands``: comma-grouped); ``digits=None``: two
    significant figures at least -- one decimal below 10, none from 10 on (5.3, 31)."""
    if digits is None:
        digits = 1 if value < 10 else 0
    return f"{value:{',' if thousands else ''}.{digits}f}"


def interval(summary: dict, *, scale: float = 1.0, digits: int | None = None, thousands: bool = False,
             unit: str = "", missing: str = "n/a") -> str:
    """``summary``'s ``mean`` [``low``, ``high``], each times ``scale`` and written as ``number``
    does, ``unit`` after the mean (``5.3 min [4.1, 6.8]``); ``missing`` when the mean is None."""
    if summary["mean"] is None:
        return missing
    mean, low, high = (number(scale * summary[key], digits, thousands) for key in ("mean", "low", "high"))
    return f"{mean}{unit} [{low}, {high}]"
