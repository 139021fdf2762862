"""What ``jattn calibrate`` writes into ``runs/<name>/``: ``calibration.npz/.yaml`` (the design,
every run's summaries, the emulators' verdicts, the held-out predictions and the cost), the
figure of the worlds not ruled out, ``fitted.yaml`` (a config: the base world with the fitted
values) and ``worlds.yaml`` (a sweep file: Fig. 8's race in worlds drawn from the region not
ruled out, beside the base world)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from jattn.artifacts.kinds import CALIBRATION
from jattn.artifacts.store import atomic_write_bytes, read_header, write_artifact
from jattn.calibration.history import (
    NROY_KEPT,
    SHOWN_WORLDS,
    WORLD_AXIS,
    fitted_point,
    settings_text,
    values_of,
)
from jattn.calibration.spec import Calibration

RACE_STAGES = ["babble", "train-reach", "compare-learners"]
RACE_SEEDS = "[0,1,2,3]"


def write(calibration: Calibration, found: dict[str, Any], run_dir: Path) -> list[Path]:
    """The artifact, its figure, the fitted config and the worlds' sweep file; their paths."""
    from jattn.figures.calibration import draw

    fitted, each, means = fitted_point(calibration, found)
    passed = found["passed"]
    shown = _drawn(passed, SHOWN_WORLDS)
    arrays = {
        "design_unit": found["unit"], "design_wave": found["waves"],
        "design_values": np.array([[p.scaled(u) for p, u in zip(calibration.parameters, row, strict=True)]
                                   for row in found["unit"]]),
        "run_point": found["runs"]["point"], "run_seed": found["runs"]["seed"],
        "run_summaries": found["runs"]["values"], "design_implausibility": each,
        "candidates_unit": found["candidates"], "candidates_implausibility": found["worst"],
        "not_ruled_out_unit": passed[:NROY_KEPT], "fitted_unit": found["unit"][fitted],
        "drawn_unit": shown,
    }
    metrics = _metrics(calibration, found, fitted, each, means)
    metrics["drawn_worlds"] = [values_of(calibration, row) for row in shown]
    path = write_artifact(run_dir, CALIBRATION.name, arrays, schema=CALIBRATION.schema, seed=0,
                          config=_described(calibration), metrics=metrics, wall_s=found["wall_s"])
    params = calibration.parameters
    title = (f"worlds not ruled out (implausibility <= {calibration.cutoff:g} on "
             f"{', '.join(s.metric.partition('.')[2] for s in calibration.targets)}): "
             f"{100 * metrics['not_ruled_out_fraction']:.1f}% of the space")
    paths = [path, draw([p.name for p in params], [p.low for p in params], [p.high for p in params],
                        [p.default for p in params], {**arrays, "cutoff": calibration.cutoff}, title,
                        run_dir / "figures" / "calibration.png")]
    paths.append(_fitted_config(calibration, found, fitted, run_dir / "fitted.yaml"))
    paths.append(_worlds_sweep(calibration, found, shown, run_dir / "worlds.yaml"))
    return paths


def _metrics(calibration: Calibration, found: dict[str, Any], fitted: int, each: np.ndarray,
             means: np.ndarray) -> dict[str, Any]:
    runs, emulators, passed = found["runs"], found["emulators"], found["passed"]
    summaries = (*calibration.targets, *calibration.held_out)
    fitted_unit = found["unit"][fitted]
    by_summary = {}
    for m, summary in enumerate(summaries):
        emulated, em_var = emulators[m].predict(fitted_unit)
        spread = emulators[m].predict(passed)[0] if len(passed) else None
        run_sd = float(np.sqrt(emulators[m].run_var))
        by_summary[summary.metric] = {
            "role": "target" if m < len(calibration.targets) else "held out",
            "paper": summary.paper, "paper_sd": round(summary.paper_sd, 6), "error": summary.error,
            "count": summary.count,
            "run_sd": round(run_sd, 6),  # one run's spread about its world's expectation (seeds)
            "base_world": _number(means[0, m]),
            "fitted_simulated": _number(means[fitted, m]),
            "fitted_emulated": _number(emulated[0]),
            # A run at the fitted world: the emulator's expectation and one run's spread about it.
            "fitted_run_interval_95": [_number(emulated[0] - 1.96 * np.sqrt(em_var[0] + run_sd ** 2)),
                                       _number(emulated[0] + 1.96 * np.sqrt(em_var[0] + run_sd ** 2))],
            "fitted_implausibility": _number(each[fitted, m]),
            "not_ruled_out_range_5_95": (None if spread is None else
                                         [_number(np.percentile(spread, q)) for q in (5, 95)]),
        }
    params, targets = calibration.parameters, len(calibration.targets)
    region = {p.name: {"range": [p.low, p.high], "default": p.default,
                       "fitted": values_of(calibration, fitted_unit)[p.name],
                       **_extent(p, passed[:, i] if len(passed) else None)}
              for i, p in enumerate(params)}
    stage_s, span_s = _compute(calibration, found)
    simulations = int(np.sum(np.all(np.isfinite(runs["values"]), axis=1)))
    return {
        "method": "history matching, a Gaussian-process emulator per summary (docs/calibration.md)",
        "cutoff": calibration.cutoff,
        "waves": list(calibration.waves), "seeds": list(calibration.seeds),
        "design_points": len(found["labels"]), "simulations": simulations,
        "failed_runs": runs["failed"],
        "candidates": int(len(found["candidates"])),
        "not_ruled_out_fraction": round(float(np.mean(found["worst"] <= calibration.cutoff)), 6),
        "least_implausible_candidate": _number(np.min(found["worst"])),
        "fitted_point": found["labels"][fitted],
        "fitted_worst_implausibility": _number(np.nanmax(each[fitted, :len(calibration.targets)])),
        "fitted_values": values_of(calibration, fitted_unit),
        # What stops the fitted world from matching: the target it misses most, and the
        # parameters it presses against an end of their range (within 5% of it).
        "fitted_worst_target": calibration.targets[int(np.nanargmax(each[fitted, :targets]))].metric,
        "fitted_at_bounds": {p.name: ("low" if u < 0.05 else "high")
                             for p, u in zip(params, fitted_unit, strict=True) if u < 0.05 or u > 0.95},
        # The emulator's own least implausible world among the candidates (not simulated).
        "least_implausible_values": values_of(calibration, found["candidates"][int(np.argmin(found["worst"]))]),
        "fitted_settings": settings_text(calibration, found, fitted),
        "summaries": by_summary,
        "parameters": region,
        "emulator_length_scales": {s.metric: [round(float(v), 4) for v in e.length_scales]
                                   for s, e in zip(summaries, emulators, strict=True)},
        # wall_s: this command's (a rerun finds its points current); design_wall_s: from the
        # design's first artifact written to its last.
        "cost": {"wall_s": round(found["wall_s"], 1), "design_wall_s": round(span_s, 1),
                 "simulations": simulations,
                 "stage_compute_s": stage_s,
                 "compute_s_per_simulation": round(sum(stage_s.values()) / max(simulations, 1), 2)},
    }


def _extent(parameter, column: np.ndarray | None) -> dict[str, Any]:
    """Where along ``parameter`` the worlds not ruled out lie: all of them, and 5-95%."""
    if column is None:
        return {"not_ruled_out": None}
    at = lambda unit: round(parameter.scaled(float(unit)), 4)  # noqa: E731
    return {"not_ruled_out": [at(column.min()), at(column.max())],
            "not_ruled_out_5_95": [at(np.percentile(column, q)) for q in (5, 95)]}


def _compute(calibration: Calibration, found: dict[str, Any]) -> tuple[dict[str, float], float]:
    """Each stage's compute over the design's points, from their artifacts' headers (a stage
    shared between points counted once: its files are the same), and the wall time from the
    first of those artifacts written to the last (the design's run, when it ran in one go)."""
    import datetime as dt

    from jattn.artifacts.kinds import KINDS
    from jattn.core.paths import run_folder
    from jattn.registry import stage

    totals: dict[str, float] = {}
    seen: set[tuple[str, int]] = set()
    stamps: list[dt.datetime] = []
    for command in calibration.stages:
        kind = KINDS[stage(command).kind.name]
        for label in found["labels"]:
            for seed in calibration.seeds:
                folder = run_folder(f"{calibration.name}/{WORLD_AXIS}-{label}_seed-{seed}")
                header = read_header(folder, kind.name)
                if header is None:
                    continue
                inode = (folder / f"{kind.name}.npz").stat().st_ino
                if (command, inode) in seen:
                    continue
                seen.add((command, inode))
                totals[command] = totals.get(command, 0.0) + float(header.get("compute_wall_s") or 0.0)
                stamps.append(dt.datetime.strptime(str(header.get("created_utc")), "%Y-%m-%dT%H:%M:%SZ"))
    span_s = (max(stamps) - min(stamps)).total_seconds() if stamps else 0.0
    return {k: round(v, 1) for k, v in totals.items()}, span_s


def _drawn(passed: np.ndarray, count: int) -> np.ndarray:
    """``count`` worlds drawn at random from those not ruled out (a fixed generator)."""
    if not len(passed):
        return passed
    rng = np.random.default_rng(0)
    return passed[rng.choice(len(passed), size=min(count, len(passed)), replace=False)]


def _described(calibration: Calibration) -> dict[str, Any]:
    return {"calibration": {
        "file": str(calibration.source), "config": str(calibration.base), "set": list(calibration.fixed),
        "seeds": list(calibration.seeds), "waves": list(calibration.waves), "cutoff": calibration.cutoff,
        "candidates": calibration.candidates, "stages": list(calibration.stages),
        "parameters": {p.name: {"range": [p.low, p.high], p.action: p.key, "default": p.default,
                                "source": p.source} for p in calibration.parameters},
        **{role: {s.metric: {"paper": s.paper, "error": s.error, "count": s.count} for s in summaries}
           for role, summaries in (("targets", calibration.targets), ("held_out", calibration.held_out))}}}


def _fitted_config(calibration: Calibration, found: dict[str, Any], fitted: int, path: Path) -> Path:
    """A config that extends the base world with the fitted world's values (configs/paper.yaml
    is this file, committed)."""
    values = values_of(calibration, found["unit"][fitted])
    settings = calibration.settings(values, found["base"])
    tree: dict[str, Any] = {"run": {"name": calibration.fitted_run}}
    for dotted, value in settings.items():
        node = tree
        *parents, leaf = dotted.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
    head = (f"# The fitted world of `jattn calibrate {calibration.source}` (design point "
            f"{found['labels'][fitted]}):\n"
            + "".join(f"#   {name} = {value}\n" for name, value in values.items())
            + f"extends: {calibration.base}\n")
    atomic_write_bytes(path, (head + yaml.safe_dump(tree, sort_keys=False, default_flow_style=None)).encode())
    return path


def _worlds_sweep(calibration: Calibration, found: dict[str, Any], shown: np.ndarray, path: Path) -> Path:
    """Fig. 8's race in the base world and in each drawn world, its named people every seed."""
    worlds = [{"value": "base", "set": {"learners.people": "named"}}]
    for i, row in enumerate(shown):
        worlds.append({"value": f"drawn-{i}", "set": {"learners.people": "named",
                       **calibration.settings(values_of(calibration, row), found["base"])}})
    spec = {"name": f"{calibration.name}-worlds", "config": str(calibration.base),
            # Half the race's seeds (8 in the default world's Fig. 8), for six worlds' cost.
            "set": [f"learners.seeds={RACE_SEEDS}"],
            "axes": {WORLD_AXIS: worlds}, "seeds": [0], "stages": RACE_STAGES,
            # The factors are mappings (factor, interval, seeds reached): the report reads them
            # from each point's learners.yaml; the sweep's table gets the areas under the curves.
            "metrics": ["learners.auc_active_same", "learners.auc_rl_same", "learners.auc_bandit_same",
                        "learners.auc_passive_same"]}
    head = ("# Fig. 8's race in worlds drawn from the region `jattn calibrate` did not rule out, beside the\n"
            "# base world, each with its five named people at every seed of the race\n"
            "# (learners.people: named).\n")
    atomic_write_bytes(path, (head + yaml.safe_dump(spec, sort_keys=False)).encode())
    return path


def _number(value: Any) -> float | None:
    value = float(value)
    return round(value, 6) if np.isfinite(value) else None
