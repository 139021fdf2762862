"""A recorded value as a table cell of the page or the README: a rate, a number, a rate with its
interval, the spread over seeds, a time. Nothing here computes a result: ``n/a``, ``not
measured`` or the command that would measure it stand where a source has no value."""

from __future__ import annotations

from typing import Any

from jattn.docs.sources import Sources


def pct(value: Any) -> str:
    return "n/a" if value is None else f"{100 * value:.1f}%"


def num(value: Any, digits: int = 2, unit: str = "") -> str:
    return "n/a" if value is None else f"{value:.{digits}f}{unit}"


def ci(s: Sources, artifact: str, key: str, interval: str | None = None) -> str:
    """A rate with its interval (``<interval>_ci_low`` / ``_ci_high``, by default ``<key>_ci_*``)."""
    value = s.metric(artifact, key)
    low, high = (s.metric(artifact, f"{interval or key}_ci_{end}") for end in ("low", "high"))
    if value is None:
        return "not measured"
    if low is not None and high is not None:
        return f"{pct(value)} [{100 * low:.1f}, {100 * high:.1f}]"
    return pct(value)


def over_seeds(s: Sources, metric: str, unit: str = "%", sweep: str = "seeds", interval: bool = True) -> str:
    """A metric over a seeds sweep's points: mean [t-interval], range; ``interval=False`` leaves the
    interval out (an accuracy's t-interval over three seeds would leave [0, 1])."""
    summary = s.sweeps.get(sweep)
    stats = ((summary or {}).get("over_seeds") or {}).get(metric) if summary else None
    if not stats or stats.get("mean") is None:
        return f"`make {sweep}`"

    def fmt(v: float) -> str:
        return f"{100 * v:.1f}" if unit == "%" else f"{v:.2f}"

    cell = f"{fmt(stats['mean'])}{'%' if unit == '%' else unit if unit == '°' else ''}"
    if interval and stats.get("ci_low") is not None:
        cell += f" [{fmt(stats['ci_low'])}, {fmt(stats['ci_high'])}]"
    if stats.get("min") is not None:
        cell += f", {fmt(stats['min'])}-{fmt(stats['max'])}"
    return cell


def pair(s: Sources, artifact: str, keys: tuple[str, ...], digits: int = 2, unit: str = "") -> str:
    """Several of an artifact's metrics, ``a / b`` and the unit."""
    return " / ".join(num(s.metric(artifact, key), digits) for key in keys) + unit


def factor(record: dict | None) -> str:
    """A factor of the learners' race: the ratio of medians [95% bootstrap], "at least" where
    censored, and the seeds that reached the level (baseline, active)."""
    if record is None:
        return "`make fig8`"
    if record.get("factor") is None:
        return f"n/a (the active learner reached it on {record['seeds_reached_active']}/{record['seeds']})"
    shown = (lambda v: f"{v:,.0f}") if record["factor"] >= 100 else (lambda v: f"{v:.1f}")
    cell = ("at least " if record["at_least"] else "") + shown(record["factor"])
    if record.get("interval"):
        cell += f" [at least {shown(record['low'])}]" if record["one_sided"] else (
            f" [{shown(record['low'])}, {shown(record['high'])}]")
    return (f"{cell} (seeds that reached it: baseline {record['seeds_reached_baseline']}/{record['seeds']}, "
            f"active {record['seeds_reached_active']}/{record['seeds']})")


def run_seed(s: Sources) -> str:
    return str((s.headers.get("evaluation") or {}).get("seed", "?"))


def sweep_seeds(s: Sources) -> str:
    seeds = ((s.sweeps.get("seeds") or {}).get("sweep") or {}).get("seeds")
    return f"seeds {min(seeds)}-{max(seeds)}" if seeds else "over seeds"


def minutes(seconds: float | None) -> str:
    if seconds is None:
        return "not measured"
    return f"{seconds / 60:.0f} min" if seconds >= 90 else f"{seconds:.0f} s"
