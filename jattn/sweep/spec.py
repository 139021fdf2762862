"""A sweep: the pipeline's stages over a grid of config overrides x seeds (``jattn sweep``).

A sweep file (YAML; ``configs/sweeps/``) says::

    name: seeds                 # runs/<name>/ [default: the file's name]
    config: ../ci.yaml          # the base config, relative to this file
    set: []                     # overrides applied to every point (dotted.key=value)
    design: grid                # grid: every combination of axis values is a point;
                                # one-at-a-time: each axis varied alone around the base
    axes:                       # dotted.key: [values]
      caregiver.ambiguity_deg: [0.0, 3.0, 6.0]
      seat_spread:              # or a name, each value setting several keys at once
        - {value: 0.5, set: {caregiver.population.seat_jitter_m: [0.025, 0.02, 0.025]}}
        - {value: 1.0, set: {caregiver.population.seat_jitter_m: [0.05, 0.04, 0.05]}}
    seeds: [0, 1, 2]            # run.seed of each point, crossed with the axes
    stages: [babble, train-reach, point, collect-headpose, train-rbfn, evaluate]
    metrics: [evaluation.same_subject_accuracy]   # <artifact>.<metric> for sweep.csv

Everything is checked before anything runs, each mistake one ``error:`` line naming the
sweep file and its key: the number of points (at most ``MAX_POINTS``, counted before any
config is loaded), repeated axis values, metrics of artifacts no stage of the sweep writes,
points that would share a folder, and every point's config (an unknown axis key or a value
of the wrong type is blamed on the axis, a bad ``set:`` entry on that entry, not on the base
config). One at a time, every axis must list the base config's own value (the point where all
axes meet, named ``base``): a value whose config equals the base's is that point, not a copy.

A point's folder is its axis values and seed, ``<axis>-<value>_..._seed-<seed>``: an axis is
named by the last part of its dotted key, or by as many parts as tell it from the other axes
(``camera.width_px`` beside ``render.width_px``); a value that is not plain text (letters,
digits, '.', '_', '-') by its index on the axis.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from jattn.config import RUN_NAME, Config, load_config
from jattn.core.errors import InputError
from jattn.core.paths import default_config
from jattn.core.yaml_file import Wording, read_yaml
from jattn.registry import STAGES, stage
from jattn.sweep.loader import Loader

KEYS = {"name", "config", "design", "set", "axes", "seeds", "stages", "metrics"}
DESIGNS = ("grid", "one-at-a-time")
DEFAULT_STAGES = ("babble", "train-reach", "point", "collect-headpose", "train-rbfn", "evaluate")
# Without ``metrics:``, those of these whose artifact the sweep's stages write.
DEFAULT_METRICS = ("evaluation.same_subject_accuracy", "evaluation.cross_subject_accuracy",
                   "evaluation.mixed_accuracy", "evaluation.closed_loop_success_rate",
                   "evaluation.closed_loop_success_rate_mixed_network")
MAX_POINTS = 10_000  # a sweep's points (axis values x seeds), counted before any config is loaded
_LABEL = re.compile(r"[A-Za-z0-9._-]+")
_NAME = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9._-]*")  # a named axis, a sweep: a plain folder name
SWEEP_FILE = "pass a sweep file (configs/sweeps/*.yaml)"


@dataclass(frozen=True)
class Point:
    """One run of the sweep: its folder name under ``runs/<sweep>/``, axis values and seed.
    ``on_axes``: the axes whose summaries it enters (one at a time: the axis it varies, or all
    for the base point)."""

    name: str
    values: dict[str, Any]
    seed: int
    overrides: tuple[str, ...]
    on_axes: tuple[str, ...]
    config: Config = field(repr=False, compare=False)


@dataclass(frozen=True)
class Sweep:
    name: str
    source: str  # the sweep file, or "command line"
    base: Path
    design: str
    fixed: tuple[str, ...]
    axes: dict[str, list[Any]]  # the values as plotted (a multi-key value's ``value``)
    base_values: dict[str, Any]  # one at a time: each axis's value in the base config
    seeds: tuple[int, ...]
    stages: tuple[str, ...]  # in pipeline order
    metrics: tuple[str, ...]
    points: tuple[Point, ...]

    def describe(self) -> dict:
        """The sweep's own definition, for ``sweep.yaml``."""
        return {"name": self.name, "source": self.source, "config": str(self.base),
                "base_run": load_config(self.base, overrides=list(self.fixed)).run.name, "design": self.design,
                "set": list(self.fixed), "axes": self.axes,
                **({"base_values": self.base_values} if self.design != "grid" else {}),
                "seeds": list(self.seeds), "stages": list(self.stages), "metrics": list(self.metrics)}


def parse_seeds(text: str) -> tuple[int, ...]:
    """``0-3`` or ``0,2,5`` (or a mix) as seeds, in the order given. The count is checked from
    the ranges' bounds before any seed is listed: at most ``MAX_POINTS``."""
    ranges: list[tuple[int, int]] = []
    for part in (part.strip() for part in text.split(",")):
        low, dash, high = part.partition("-")
        try:
            bounds = (int(low), int(high) if dash else int(low))
        except ValueError:
            negative = " (not negative)" if part.startswith("-") else ""
            raise InputError(f"--seeds {text!r}: expected seeds like 0-3 or 0,2,5{negative}") from None
        if min(bounds) < 0:
            raise InputError(f"--seeds {text!r}: expected seeds like 0-3 or 0,2,5 (not negative)")
        if bounds[1] < bounds[0]:
            raise InputError(f"--seeds {text!r}: {part}: a range goes low-high ({bounds[1]}-{bounds[0]})")
        ranges.append(bounds)
    count, reach = 0, -1  # the seeds the ranges cover together, overlaps counted once
    for low, high in sorted(ranges):
        if high > reach:
            count += high - max(low, reach + 1) + 1
            reach = high
    if count > MAX_POINTS:
        raise InputError(f"--seeds {text!r}: {count} seeds; a sweep has at most {MAX_POINTS} points")
    return tuple(dict.fromkeys(itertools.chain.from_iterable(range(low, high + 1) for low, high in ranges)))


def load_sweep(path: Path | None, config: Path | None, seeds: tuple[int, ...] | None = None,
               overrides: list[str] | None = None, name: str | None = None) -> Sweep:
    """The sweep of ``path`` (or, without one, the whole pipeline of ``config`` over ``seeds``),
    with command-line ``seeds`` and ``overrides`` taking precedence; every point's config checked.

    The base config is ``config`` when given (``--config``: ``make seeds CONFIG=...`` sweeps
    that config), else the file's ``config:``, else ``configs/default.yaml``; a file's
    ``config:`` is checked either way."""
    spec: dict[str, Any] = {}
    base = config if config is not None else default_config()
    where = str(path) if path is not None else "the sweep"
    if path is not None:
        spec = _read(path)
        if "config" in spec:
            named = _base(path, spec["config"])
            base = config if config is not None else named
    return build_sweep(spec, base, where, str(path) if path else "command line", seeds, overrides,
                       name or (None if spec.get("name") else path.stem if path else None))


def build_sweep(spec: dict[str, Any], base: Path, where: str, source: str, seeds: tuple[int, ...] | None = None,
                overrides: list[str] | None = None, name: str | None = None) -> Sweep:
    """The sweep a mapping of sweep keys describes (``config:`` aside: ``base``), every point's config
    checked, each mistake one line beginning with ``where`` (``jattn calibrate``'s designs too)."""
    design = spec.get("design", "grid")
    if design not in DESIGNS:
        raise InputError(f"{where}: design must be one of {', '.join(DESIGNS)}, not {design!r}")
    axes = _axes(spec.get("axes") or {}, where)
    fixed = tuple(_strings(spec.get("set") or [], where, "set"))
    chosen = seeds or tuple(_ints(spec.get("seeds") or [0], where))
    stages = _stages(spec.get("stages") or DEFAULT_STAGES, where)
    metrics = _metrics(spec.get("metrics"), stages, where, bool(axes))
    sweep_name = name or str(spec.get("name") or "sweep")
    if not _NAME.fullmatch(sweep_name):
        raise InputError(f"{where}: name {sweep_name!r}: one plain folder name under runs/ (letters, "
                         "digits, '.', '_' and '-', not starting with '.')")
    _count(design, axes, chosen, where, seeds is not None)
    loader = Loader(base, where, fixed, tuple(overrides or []))
    plotted = {key: [value for value, _ in values] for key, values in axes.items()}
    labels = _axis_labels(list(axes))
    if design == "grid":
        plans, base_values = _grid(axes, labels), {}
    else:
        plans, base_values = _one_at_a_time(axes, labels, loader, where)
    points = _points(sweep_name, plans, chosen, loader, where)
    return Sweep(sweep_name, source, base, design, loader.fixed, plotted,
                 base_values, chosen, stages, metrics, tuple(points))


Axis = list[tuple[Any, tuple[str, ...]]]  # per value: (as plotted, its dotted.key=value overrides)


@dataclass(frozen=True)
class _Plan:
    """A point before its seed: its label, axis values, the axis values' parts (key, value,
    overrides), the axes it enters, and its config (loaded once, for every seed)."""

    label: str
    values: dict[str, Any]
    parts: tuple[tuple[str, Any, tuple[str, ...]], ...]
    on_axes: tuple[str, ...]
    config: Config | None = None


def _axes(axes: Any, where: str) -> dict[str, Axis]:
    """Each axis's values with the overrides that set them: ``dotted.key: [values]``, or a
    name with ``{value: V, set: {dotted.key: v, ...}}`` values."""
    if not isinstance(axes, dict):
        raise InputError(f"{where}: axes must be a mapping of dotted.key: [values]")
    parsed = {}
    for key, values in axes.items():
        if not isinstance(values, list) or not values:
            raise InputError(f"{where}: axes.{key} must be a non-empty list of values")
        if not all(isinstance(value, dict) for value in values):
            _not_run(key, key, where)
            parsed[key] = [(value, (f"{key}={_yaml(value)}",)) for value in values]
        else:
            if not _NAME.fullmatch(str(key)):
                raise InputError(f"{where}: axes.{key}: an axis name is letters, digits, '.', '_' and '-' "
                                 "(not starting with '.')")
            parsed[key] = []
            for value in values:
                sets = value.get("set")
                if set(value) != {"value", "set"} or not isinstance(sets, dict) or not sets:
                    raise InputError(f"{where}: axes.{key}: each value is "
                                     "{value: V, set: {dotted.key: v, ...}}")
                for dotted in sets:
                    _not_run(key, dotted, where)
                parsed[key].append((value["value"], tuple(f"{k}={_yaml(v)}" for k, v in sets.items())))
        plotted = [value for value, _ in parsed[key]]
        for index, value in enumerate(plotted):
            # Equal values, or values written alike (the summaries and figures go by their text).
            twins = [other for other in plotted[:index] if other == value or str(other) == str(value)]
            if twins:
                again = "" if twins[0] is value or repr(twins[0]) == repr(value) else f" (as {twins[0]!r})"
                raise InputError(f"{where}: axes.{key}: the value {value!r} is listed twice{again}; "
                                 "list each value once")
    return parsed


def _not_run(axis: str, dotted: Any, where: str) -> None:
    if str(dotted).split(".")[0] == "run":
        raise InputError(f"{where}: axes.{axis}: {dotted}: run.* is each point's own (its folder and "
                         "seed); sweep seeds with seeds:")


def _count(design: str, axes: dict[str, Axis], seeds: tuple[int, ...], where: str, flag: bool) -> None:
    """Refuse more than ``MAX_POINTS`` points, counted from the axes and seeds alone."""
    sizes = [len(values) for values in axes.values()]
    combinations = math.prod(sizes) if design == "grid" else 1 + sum(size - 1 for size in sizes)
    if combinations * len(seeds) > MAX_POINTS:
        shape = " x ".join([*map(str, sizes), f"{len(seeds)} seeds"]) if design == "grid" else \
            f"{combinations} axis points x {len(seeds)} seeds"
        raise InputError(f"{where}: the sweep would have {combinations * len(seeds)} points ({shape}); "
                         f"at most {MAX_POINTS}: fewer {'--seeds' if flag else 'seeds'} or axis values")


def _axis_labels(keys: list[str]) -> dict[str, str]:
    """Each axis's name in point folders: the last part of its dotted key, or as many last parts
    as tell it from every other axis (its whole key at most)."""
    parts = {key: str(key).split(".") for key in keys}
    labels = {}
    for key in keys:
        for n in range(1, len(parts[key]) + 1):
            label = ".".join(parts[key][-n:])
            if all(".".join(parts[other][-n:]) != label for other in keys if other != key):
                break
        labels[key] = label
    return labels


def _grid(axes: dict[str, Axis], labels: dict[str, str]) -> list[_Plan]:
    plans = []
    keys = list(axes)
    for combination in itertools.product(*(range(len(axes[key])) for key in keys)):
        chosen = [(key, *axes[key][index]) for key, index in zip(keys, combination, strict=True)]
        values = {key: value for key, value, _ in chosen}
        label = "_".join(f"{labels[key]}-{_label(values[key], index)}"
                         for key, index in zip(keys, combination, strict=True))
        plans.append(_Plan(label, values, tuple(chosen), tuple(keys)))
    return plans


def _one_at_a_time(axes: dict[str, Axis], labels: dict[str, str], loader: Loader,
                   where: str) -> tuple[list[_Plan], dict[str, Any]]:
    """The base point, then each axis's other values with the rest at the base config's."""
    reference = loader.load()
    base_values, varied = {}, []
    for key, values in axes.items():
        for index, (value, sets) in enumerate(values):
            part = (key, value, sets)
            config = loader.load((part,))
            if config == reference:
                base_values.setdefault(key, value)
            else:
                varied.append((key, index, part, config))
        if key not in base_values:
            raise InputError(f"{where}: axes.{key}: one at a time, an axis lists the base config's own "
                             "value among its values (the point where the axes meet)")
    plans = [_Plan("base", dict(base_values), (), tuple(axes), reference)]
    for key, index, part, config in varied:
        plans.append(_Plan(f"{labels[key]}-{_label(part[1], index)}", {**base_values, key: part[1]}, (part,),
                           (key,), config))
    return plans, base_values


def _points(sweep: str, plans: list[_Plan], seeds: tuple[int, ...], loader: Loader, where: str) -> list[Point]:
    """Every plan at every seed, once it is sure no two share a folder: one config load per plan,
    its seed and run name set per point (as ``load_config(seed=, run=)`` would)."""
    names: dict[str, _Plan] = {}
    for plan in plans:
        for seed in seeds:
            name = f"{plan.label}_seed-{seed}" if plan.label else f"seed-{seed}"
            if not RUN_NAME.fullmatch(f"{sweep}/{name}"):
                raise InputError(f"{where}: point {name!r}: not a plain folder name (letters, digits, '.', "
                                 "'_' and '-'); rename the axis")
            if name in names:
                raise InputError(f"{where}: two points would both be runs/{sweep}/{name} ("
                                 f"{_describe(names[name])} and {_describe(plan)}); give their axes or "
                                 "values names that differ in letters, digits, '.', '_' or '-'")
            names[name] = plan
    points = []
    for plan in plans:
        config = plan.config or loader.load(plan.parts, f"point {plan.label}")
        overrides = (*loader.fixed, *(item for _, _, sets in plan.parts for item in sets))
        for seed in seeds:
            name = f"{plan.label}_seed-{seed}" if plan.label else f"seed-{seed}"
            run = dataclasses.replace(config.run, seed=seed, name=f"{sweep}/{name}")
            points.append(Point(name, plan.values, seed, overrides, plan.on_axes,
                                dataclasses.replace(config, run=run)))
    return points


def _describe(plan: _Plan) -> str:
    return ", ".join(f"{key}={value!r}" for key, value, _ in plan.parts) or "the base config"


def _label(value: Any, index: int) -> str:
    """A value as it appears in a point's folder name (its index if it has other characters)."""
    text = str(value)
    return text if _LABEL.fullmatch(text) else str(index)


def _yaml(value: Any) -> str:
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()


def _read(path: Path) -> dict[str, Any]:
    # Wording's defaults are the sweep's words (a folder, not UTF-8, unreadable, not valid YAML...).
    spec = read_yaml(path, Wording(hint=SWEEP_FILE, missing="{path}: no such sweep file; {hint}"))
    if not isinstance(spec, dict):
        raise InputError(f"{path}: a sweep file is a mapping ({', '.join(sorted(KEYS))})")
    unknown = sorted(set(spec) - KEYS, key=str)
    if unknown:
        raise InputError(f"{path}: unknown key {unknown[0]!r} (known: {', '.join(sorted(KEYS))})")
    return spec


def _base(path: Path, value: Any) -> Path:
    """The sweep file's ``config:``, relative to it."""
    if not isinstance(value, str) or not value:
        raise InputError(f"{path}: config must be a config file's path, relative to the sweep file")
    base = (path.parent / value).resolve()
    if not base.is_file():
        raise InputError(f"{path}: config: {value!r}: no such config file ({base}); the path is relative "
                         "to the sweep file")
    return base


def _stages(values: Any, where: str) -> tuple[str, ...]:
    """The sweep's stages, known ones only, in pipeline order (each once)."""
    known = [item.command for item in STAGES]
    for command in _strings(values, where, "stages"):
        if command not in known:
            raise InputError(f"{where}: stages: unknown stage {command!r} (one of {', '.join(known)})")
    return tuple(command for command in known if command in values)


def _metrics(values: Any, stages: tuple[str, ...], where: str, axes: bool) -> tuple[str, ...]:
    """``<artifact>.<metric>`` names, each of an artifact a stage of the sweep writes (without
    ``metrics:``, the default metrics the stages write; a sweep with ``axes`` needs at least one)."""
    written = [stage(command).artifact for command in stages if stage(command).artifact]
    if not values:
        chosen = tuple(name for name in DEFAULT_METRICS if name.partition(".")[0] in written)
        if not chosen and axes:  # axes to summarise and plot, and nothing to summarise: say so now
            raise InputError(f"{where}: metrics: the stages ({', '.join(stages)}) write none of the default "
                             "metrics (the evaluation's accuracies); list <artifact>.<metric> to report")
        return chosen
    for name in _strings(values, where, "metrics"):
        artifact, dot, key = name.partition(".")
        if not (dot and key):
            raise InputError(f"{where}: metrics: {name!r}: a metric is <artifact>.<metric>, e.g. "
                             f"{written[0] if written else 'evaluation'}.<metric>")
        if artifact not in written:
            raise InputError(f"{where}: metrics: {name!r}: no stage of the sweep writes {artifact!r} "
                             f"(its artifacts: {', '.join(written) or 'none'})")
    return tuple(dict.fromkeys(values))


def _strings(values: Any, where: str, key: str) -> list[str]:
    if not isinstance(values, (list, tuple)) or not all(isinstance(v, str) for v in values):
        raise InputError(f"{where}: {key} must be a list of strings")
    return list(values)


def _ints(values: Any, where: str) -> list[int]:
    if not isinstance(values, list) or not values or not all(
            isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in values):
        raise InputError(f"{where}: seeds must be a non-empty list of non-negative integers")
    if len(set(values)) != len(values):
        twice = next(v for k, v in enumerate(values) if v in values[:k])
        raise InputError(f"{where}: seeds: {twice} is listed twice; list each seed once")
    return values
