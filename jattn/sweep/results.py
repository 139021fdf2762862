"""A sweep's results: ``sweep.csv`` (a row per point), ``sweep.yaml`` (the sweep, provenance and,
per axis value, each metric's mean and 95% interval over seeds) and a figure per axis."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from jattn.artifacts.provenance import git_state
from jattn.artifacts.store import atomic_write_bytes, read_header
from jattn.core.paths import run_folder
from jattn.evaluation.censored import MIN_SEEDS
from jattn.evaluation.intervals import share_interval, t_interval
from jattn.sweep.runner import Outcome
from jattn.sweep.spec import Sweep


def metric_values(sweep: Sweep, outcome: Outcome) -> dict[str, float | None]:
    """The point's chosen metrics (``artifact.metric``) from its artifacts' headers."""
    values: dict[str, float | None] = {}
    headers: dict[str, dict] = {}
    for name in sweep.metrics:
        artifact, _, key = name.partition(".")
        value = None if outcome.failed else _header(sweep, outcome, artifact, headers).get(key)
        values[name] = float(value) if isinstance(value, (int, float)) else None
    return values


def unknown_metrics(sweep: Sweep, outcomes: list[Outcome]) -> str:
    """One line naming the chosen metrics that no complete point's artifact has as a number
    (a metric's name is known only once an artifact holds it), with the numbers the artifact
    does hold; '' if every metric is in some point, or no point is complete."""
    complete = [outcome for outcome in outcomes if not outcome.failed]
    cache: dict[str, dict[str, dict]] = {outcome.point.name: {} for outcome in complete}
    problems = []
    for name in sweep.metrics:
        artifact, _, key = name.partition(".")
        found, numbers = [], set()
        for outcome in complete:  # until one holds it as a number: mostly the first
            header = _header(sweep, outcome, artifact, cache[outcome.point.name])
            if isinstance(header.get(key), (int, float)):
                break
            found += [header[key]] if key in header else []
            numbers |= {k for k, v in header.items() if isinstance(v, (int, float)) and not isinstance(v, bool)}
        else:
            if not complete or found and all(value is None for value in found):
                continue  # no point to tell, or a metric with no value in these runs (null)
            kind = next((type(value).__name__ for value in found if value is not None), None)
            what = f"is {kind}, not a number, in" if kind else "is not a metric of"
            listed = ", ".join(sorted(numbers)) or "none"
            problems.append(f"{name!r} {what} {artifact}.yaml (its numbers: {listed})")
    if not problems:
        return ""
    return (f"{sweep.source}: metrics: " + "; ".join(problems)
            + f"; results written to {run_folder(sweep.name)} without them: fix metrics:")


def _header(sweep: Sweep, outcome: Outcome, artifact: str, cache: dict[str, dict]) -> dict:
    """The ``metrics`` of a point's ``<artifact>.yaml`` ({} if it has none), read once per ``cache``."""
    if artifact not in cache:
        header = read_header(run_folder(sweep.name) / outcome.point.name, artifact)
        metrics = header.get("metrics") if isinstance(header, dict) else None
        cache[artifact] = metrics if isinstance(metrics, dict) else {}
    return cache[artifact]


def is_share(metric: str) -> bool:
    """Whether a metric is a share in [0, 1] by its name: an accuracy or a rate (``_rate``)."""
    key = metric.partition(".")[2] or metric
    return "accuracy" in key or key.endswith("_rate") or "_rate_" in key


def interval(values: list[float], share: bool = False) -> dict[str, float | int | None]:
    """Mean and 95% interval of the mean over seeds, with their sd, min and max (n): a t-interval
    (``t_interval``), on the logit scale for a ``share`` so that it stays in [0, 1]
    (``share_interval``); no interval below ``MIN_SEEDS`` seeds (one of two seeds is no interval)."""
    data = np.array([v for v in values if v is not None], dtype=float)
    if not len(data):
        return {"n": 0, "mean": None, "ci_low": None, "ci_high": None, "sd": None, "min": None, "max": None}
    mean, low, high = (float(end) for end in (share_interval if share else t_interval)(data))
    spread = {"min": float(data.min()), "max": float(data.max())}
    if len(data) < MIN_SEEDS:
        return {"n": int(len(data)), "mean": mean, "ci_low": None, "ci_high": None,
                "sd": float(data.std(ddof=1)) if len(data) > 1 else None, **spread}
    return {"n": int(len(data)), "mean": mean, "ci_low": low, "ci_high": high, "sd": float(data.std(ddof=1)),
            **spread}


def write_results(sweep: Sweep, outcomes: list[Outcome], wall_s: float) -> list[Path]:
    """Write sweep.csv, sweep.yaml and the per-axis figures; their paths."""
    folder = run_folder(sweep.name)
    rows = [(outcome, metric_values(sweep, outcome)) for outcome in outcomes]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    varies = ["varies"] if sweep.design != "grid" else []  # the axis a point varies ('' for the base)
    writer.writerow(["point", *varies, *sweep.axes, "seed", "status", *sweep.metrics])
    for outcome, values in rows:
        status = f"failed in {outcome.failed[0]}" if outcome.failed else "complete"
        point = outcome.point
        axis = [point.on_axes[0] if len(point.on_axes) == 1 else ""] if varies else []
        writer.writerow([point.name, *axis, *(point.values[key] for key in sweep.axes),
                         point.seed, status, *("" if values[m] is None else repr(values[m])
                                               for m in sweep.metrics)])
    csv_path = folder / "sweep.csv"
    atomic_write_bytes(csv_path, buffer.getvalue().encode())
    summary = {
        "sweep": sweep.describe(),
        "git": git_state(),
        # The wall time of the run that last computed a stage: a rerun that finds every point
        # current keeps the previous run's (its own is run_wall_s), so that a timing survives it.
        "wall_s": round(wall_s if any(o.computed for o in outcomes) else _previous_wall_s(folder, wall_s), 1),
        "run_wall_s": round(wall_s, 1),
        "points": {o.point.name: {"seed": o.point.seed, "values": o.point.values,
                                  "status": "failed" if o.failed else "complete",
                                  **({"failed_stage": o.failed[0], "error": o.failed[1]} if o.failed else {}),
                                  "computed": o.computed, "reused": o.reused, "skipped": o.skipped}
                   for o in outcomes},
        "over_seeds": _summaries(sweep, rows),
    }
    yaml_path = folder / "sweep.yaml"
    atomic_write_bytes(yaml_path, yaml.dump(summary, Dumper=_PlainDumper, sort_keys=False).encode())
    return [csv_path, yaml_path, *_figures(sweep, summary["over_seeds"], folder)]


def _previous_wall_s(folder: Path, otherwise: float) -> float:
    """``wall_s`` of the sweep.yaml already in ``folder``, or ``otherwise``."""
    try:
        previous = yaml.safe_load((folder / "sweep.yaml").read_text()) or {}
    except (OSError, yaml.YAMLError):
        return otherwise
    value = previous.get("wall_s") if isinstance(previous, dict) else None
    return float(value) if isinstance(value, (int, float)) else otherwise


class _PlainDumper(yaml.SafeDumper):
    """Writes repeated values out in full: no YAML anchors for a reader to resolve."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def _summaries(sweep: Sweep, rows: list[tuple[Outcome, dict]]) -> dict[str, Any]:
    """Per metric: over all points when there are no axes, else per axis and value (over the
    points on that axis: one at a time, those varying it and the base)."""
    if not sweep.axes:
        return {metric: interval([values[metric] for _, values in rows], is_share(metric))
                for metric in sweep.metrics}
    return {axis: {str(value): {metric: interval([v[metric] for o, v in rows
                                                  if axis in o.point.on_axes and o.point.values[axis] == value],
                                                 is_share(metric))
                                for metric in sweep.metrics}
                   for value in sweep.axes[axis]}
            for axis in sweep.axes}


def _figures(sweep: Sweep, summaries: dict[str, Any], folder: Path) -> list[Path]:
    """Each metric against each axis's values, with the 95% interval over seeds and the paper's
    number as a line where it has one."""
    if not sweep.axes:
        return []
    from jattn.figures.plots import pyplot, save
    from jattn.figures.report import load_paper

    paper = load_paper()
    plt, paths = pyplot(), []
    columns = min(4, len(sweep.metrics))
    rows = -(-len(sweep.metrics) // columns)
    for axis, by_value in summaries.items():
        figure, axes = plt.subplots(rows, columns, figsize=(3.4 * columns, 2.9 * rows), squeeze=False,
                                    layout="constrained")
        for spare in axes.flat[len(sweep.metrics):]:
            spare.set_visible(False)
        labels = list(by_value)
        values = sweep.axes[axis]
        numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
        x = np.array(values, dtype=float) if numeric else np.arange(len(labels))
        for panel, metric in zip(axes.flat, sweep.metrics, strict=False):
            stats = [by_value[label][metric] for label in labels]
            means = np.array([np.nan if s["mean"] is None else s["mean"] for s in stats])
            low = np.array([np.nan if s["ci_low"] is None else s["ci_low"] for s in stats])
            high = np.array([np.nan if s["ci_high"] is None else s["ci_high"] for s in stats])
            panel.errorbar(x, means, yerr=[np.nan_to_num(means - low), np.nan_to_num(high - means)],
                           fmt="o-", capsize=3)
            key = metric.partition(".")[2]
            if isinstance(paper.get(key), (int, float)):
                panel.axhline(paper[key], color="grey", ls="--", lw=1, label="paper")
            if axis in sweep.base_values:
                at = values.index(sweep.base_values[axis])
                panel.axvline(x[at], color="tab:green", ls=":", lw=1, label="base config")
            if isinstance(paper.get(key), (int, float)) or axis in sweep.base_values:
                panel.legend(fontsize=7)
            if not numeric:
                panel.set_xticks(x, labels, fontsize=7)
            panel.set_xlabel(axis, fontsize=8)
            panel.set_title(key, fontsize=8)
            if is_share(metric):  # accuracies and rates on their whole scale
                panel.set_ylim(0, 1)
        figure.suptitle(f"sweep {sweep.name}: mean and 95% interval over seeds", fontsize=9)
        paths.append(save(figure, folder / "figures" / f"{axis}.png"))
    return paths
