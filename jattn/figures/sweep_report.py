"""The parts of ``report.md`` read from sweeps: the spread over seeds (``make seeds``) beside
the protocol table, and what the invented caregiver parameters decide (``make sensitivity``).

A sweep enters a run's report when its base config is the run's (``sweep.yaml``'s
``base_run``); the report names the sweep file and the commit it ran at. Nothing here
computes a result: it reads ``runs/<sweep>/sweep.yaml``, which ``jattn sweep`` wrote.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from jattn.figures.text import percent

SEEDS, SENSITIVITY = "seeds", "caregiver"  # runs/<name>/: configs/sweeps/<name>.yaml
ACCURACIES = (("same-subject", "evaluation.same_subject_accuracy", "same_subject_accuracy"),
              ("cross-subject", "evaluation.cross_subject_accuracy", "cross_subject_accuracy"),
              ("mixed", "evaluation.mixed_accuracy", "mixed_accuracy"),
              ("closed loop, own network", "evaluation.closed_loop_success_rate", None),
              ("closed loop, mixed network", "evaluation.closed_loop_success_rate_mixed_network", None))


def folder(name: str, run_name: str) -> str:
    """The folder under runs/ of a run's ``make seeds`` / ``make sensitivity`` sweep: the sweep's
    name for the default run, ``<run>-<name>`` for another (the Makefile's SWEEP_PREFIX), so
    sweeps of two configs do not share points."""
    return name if run_name == "default" else f"{run_name}-{name}"


def load(runs: Path, name: str, run_name: str) -> dict[str, Any] | None:
    """``runs/<folder>/sweep.yaml`` if it exists, is readable and was swept around ``run_name``'s
    config; else None (the report then says how to measure it)."""
    path = runs / folder(name, run_name) / "sweep.yaml"
    try:
        summary = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError):
        return None
    if not isinstance(summary, dict) or summary.get("sweep", {}).get("base_run") != run_name:
        return None
    return summary


def _number(value: float | None, unit: str) -> str:
    if value is None or not np.isfinite(value):
        return "n/a"
    return percent(value) if unit == "%" else f"{value:.2f}"


def _provenance(summary: dict[str, Any]) -> str:
    git = summary.get("git") or {}
    commit = str(git.get("commit", "unknown"))[:7] + (" (uncommitted changes)" if git.get("dirty") else "")
    return f"`{summary['sweep']['source']}`, code {commit}"


def over_seeds(summary: dict[str, Any] | None, metric: str, unit: str = "%") -> str:
    """A protocol-table cell: mean [95% t-interval] and the range over the sweep's seeds."""
    if summary is None:
        return "`make seeds`"
    stats = (summary.get("over_seeds") or {}).get(metric)
    if not stats or stats.get("mean") is None:
        return "not in the sweep"
    low, high = _number(stats["ci_low"], unit), _number(stats["ci_high"], unit)
    cell = f"{_number(stats['mean'], unit)} [{low}, {high}]"
    if stats.get("min") is not None:
        cell += f" ({_number(stats['min'], unit)}-{_number(stats['max'], unit)})"
    return cell


def seeds_note(summary: dict[str, Any] | None) -> str:
    if summary is None:
        return ("*Over seeds*: not measured in this checkout; `make seeds` runs the whole pipeline over "
                "five more seeds and fills the column.")
    seeds = summary["sweep"]["seeds"]
    return (f"*Over seeds*: the whole pipeline again for seeds {', '.join(map(str, seeds))} (a different "
            f"afternoon: babbling, pointing and every caregiver response drawn anew, the same five "
            f"people) -- the mean, its 95% t-interval over the {len(seeds)} seeds and, in brackets, "
            f"their range ({_provenance(summary)}). The jattn column's intervals are over re-splits of "
            "this run's one collection.")


def sensitivity(summary: dict[str, Any] | None, paper: dict) -> str:
    """The section on what each invented caregiver parameter decides, with the inverse reading."""
    title = "## What the invented caregiver parameters decide"
    if summary is None:
        return "\n".join([title, "", "Not measured in this checkout: `make sensitivity` "
                          "(`configs/sweeps/caregiver.yaml`) varies each one alone over five seeds."])
    sweep, by_axis = summary["sweep"], summary["over_seeds"]
    seeds = sweep["seeds"]
    resolution = ", ".join(f"`{item}`" for item in sweep["set"] if item.startswith("evaluate."))
    lines = [title, "",
             f"Each parameter nobody measured, varied alone around the default world, over seeds "
             f"{', '.join(map(str, seeds))}, with five new people drawn from the population for every "
             f"seed instead of the five fixed subjects ({_provenance(summary)}; per-point results in "
             f"`runs/{sweep['name']}/sweep.csv`, figures in `runs/{sweep['name']}/figures/`). Each cell: "
             "the mean over seeds [95% t-interval]; the base config's value in bold. The evaluation "
             f"runs at a sweep's resolution ({resolution}), so a "
             "cell's spread is the seeds' and the people's, not the re-splits'.", ""]
    for axis, values in sweep["axes"].items():
        base = sweep.get("base_values", {}).get(axis)
        lines += [f"**{axis}**", "", "| value | " + " | ".join(label for label, _, _ in ACCURACIES) + " |",
                  "|---|" + "---|" * len(ACCURACIES)]
        for value in values:
            stats = by_axis[axis][str(value)]
            shown = f"**{value}**" if value == base else f"{value}"
            cells = [_cell(stats[metric]) for _, metric, _ in ACCURACIES]
            lines.append(f"| {shown} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += _findings(sweep, by_axis)
    lines += ["", *_inverse(sweep, by_axis, paper)]
    return "\n".join(lines)


def _cell(stats: dict) -> str:
    if stats.get("mean") is None:
        return "n/a"
    return f"{percent(stats['mean'])} [{percent(stats['ci_low'])}, {percent(stats['ci_high'])}]"


def _means(by_axis: dict, axis: str, values: list, metric: str) -> np.ndarray:
    return np.array([np.nan if by_axis[axis][str(v)][metric]["mean"] is None
                     else by_axis[axis][str(v)][metric]["mean"] for v in values], dtype=float)


# The findings a reader takes from the default run, each as (statement, metric above, metric below).
FINDINGS = (
    ("same-subject recognition beats mixed", "evaluation.same_subject_accuracy", "evaluation.mixed_accuracy"),
    ("mixed recognition beats cross-subject", "evaluation.mixed_accuracy", "evaluation.cross_subject_accuracy"),
    ("the closed loop with her own network beats the mixed network",
     "evaluation.closed_loop_success_rate", "evaluation.closed_loop_success_rate_mixed_network"),
    ("the closed loop with her own network beats same-subject recognition at the extraction delay",
     "evaluation.closed_loop_success_rate", "evaluation.same_subject_accuracy"),
)


def _findings(sweep: dict, by_axis: dict) -> list[str]:
    """Whether each finding holds at every value of every axis: by the seed means, and whether
    the two 95% intervals are apart."""
    lines = ["**Which findings hold across the plausible range** (by the means over seeds; "
             "*apart*: the two 95% intervals do not overlap)", ""]
    for statement, above, below in FINDINGS:
        fails, apart, total = [], 0, 0
        for axis, values in sweep["axes"].items():
            for value in values:
                high, low = by_axis[axis][str(value)][above], by_axis[axis][str(value)][below]
                if high["mean"] is None or low["mean"] is None:
                    continue
                total += 1
                if high["mean"] <= low["mean"]:
                    fails.append(f"{axis} = {value}")
                elif None not in (high["ci_low"], low["ci_high"]) and high["ci_low"] > low["ci_high"]:
                    apart += 1
        verdict = (f"holds at all {total} settings ({apart} apart)" if not fails else
                   f"fails at {', '.join(fails)} (holds at {total - len(fails)} of {total}, {apart} apart)")
        lines.append(f"- {statement}: {verdict}.")
    return lines


def _inverse(sweep: dict, by_axis: dict, paper: dict) -> list[str]:
    """Where along each axis the mean would reach the paper's number, by linear interpolation
    between swept values: a reading of the model, not a setting of it."""
    targets = [(label, key) for label, _, key in ACCURACIES if key]
    lines = ["**Where the paper's numbers would lie under this model** -- an inverse reading: for each "
             "parameter alone, the value at which the mean over seeds would equal the paper's (linear "
             "between swept values). It says what the model would need, not what people do; the "
             "defaults were not moved toward it.", "",
             "| parameter | " + " | ".join(f"{label} = {percent(paper[key])}" for label, key in targets) + " |",
             "|---|" + "---|" * len(targets)]
    for axis, values in sweep["axes"].items():
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            continue
        cells = []
        for _, metric, key in ACCURACIES:
            if key is None:
                continue
            means = _means(by_axis, axis, values, metric)
            cells.append(_crossing(np.array(values, dtype=float), means, float(paper[key])))
        lines.append(f"| {axis} | " + " | ".join(cells) + " |")
    return lines


def _crossing(x: np.ndarray, means: np.ndarray, target: float) -> str:
    order = np.argsort(x)
    x, means = x[order], means[order]
    found = []
    for k in range(len(x) - 1):
        a, b = means[k] - target, means[k + 1] - target
        if np.isfinite(a) and np.isfinite(b) and a * b <= 0 and a != b:
            found.append(x[k] + (x[k + 1] - x[k]) * a / (a - b))
    if found:
        return " or ".join(f"at {value:.3g}" for value in found)
    finite = means[np.isfinite(means)]
    if not len(finite):
        return "n/a"
    return f"not within {x[0]:g}-{x[-1]:g} (means {percent(finite.min())}-{percent(finite.max())})"
