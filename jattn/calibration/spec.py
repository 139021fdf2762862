"""A calibration file (``configs/calibrations/doniec2006.yaml``): which invented parameters, within which
plausible ranges, against which of the paper's numbers, with which held out.

    name: calibration             # runs/<name>/: the design points and calibration.npz/.yaml
    fitted_run: paper             # run.name of the fitted config (fitted.yaml) [default: <name>-fitted]
    config: default.yaml          # the world calibrated, relative to this file
    set: [collect.perception=statistical]   # overrides of every design point (its cheap mode)
    seeds: [0, 1]                 # every design point runs at each
    waves: [30, 20]               # design points per wave of history matching
    cutoff: 3.0                   # a world is ruled out where an implausibility exceeds it
    candidates: 20000             # points of the space the emulators are evaluated at
    parameters:
      seat_scale:                 # a name; its folder label and the figure's axis
        range: [0.0, 2.0]
        scale: caregiver.subjects.*.seat_offset_m   # each subject's value times this
        default: 1.0              # the base world's own value of it
        source: why this range
    targets:                      # calibrated on
      evaluation.same_subject_accuracy: {paper: 0.95, error: binomial, count: 100, source: ...}
    held_out:                     # predicted, never fitted
      evaluation.cross_subject_accuracy: {paper: 0.62, error: binomial, count: 100, source: ...}

A parameter acts on one dotted key (``key``: its value) or on every subject's (``*`` in the key)
in one of three ways: ``scale`` (the base value times it), ``shift`` (plus it) or ``spread``
(the subjects' mean plus it times each one's departure from that mean). Parameters on the same
key act in the file's order. A summary's ``error`` is the paper's own sampling error at its
``count``: ``binomial`` (a share), ``count`` (a number of the count), ``mean`` (with ``sd``) or
``sd`` (a standard deviation of ``count`` values).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from jattn.config import Config, load_config
from jattn.core.errors import InputError
from jattn.core.yaml_file import Wording, read_yaml

KEYS = {"name", "config", "set", "seeds", "waves", "cutoff", "candidates", "stages", "parameters",
        "targets", "held_out", "fitted_run"}
ACTIONS = ("key", "scale", "shift", "spread")
ERRORS = ("binomial", "count", "mean", "sd")
STAGES_DEFAULT = ("babble", "train-reach", "point", "collect-headpose", "train-rbfn", "evaluate")
MAX_DESIGN_POINTS = 1000
CALIBRATION_FILE = "pass a calibration file (configs/calibrations/doniec2006.yaml)"


@dataclass(frozen=True)
class Parameter:
    name: str
    low: float
    high: float
    action: str  # one of ACTIONS
    key: str  # dotted; '*' stands for every subject
    default: float  # the base world's value
    source: str

    def scaled(self, unit: float) -> float:
        """The parameter's value at ``unit`` in [0, 1] of its range."""
        return self.low + unit * (self.high - self.low)


@dataclass(frozen=True)
class Summary:
    """One of the paper's numbers: the metric it is compared with, and the paper's sampling error."""

    metric: str  # <artifact>.<metric>
    paper: float
    error: str
    count: int
    sd: float | None
    source: str

    @property
    def paper_sd(self) -> float:
        """The paper's sampling error of its own number, at its count."""
        n, p = self.count, self.paper
        if self.error == "binomial":
            return math.sqrt(p * (1 - p) / n)
        if self.error == "count":
            return math.sqrt(n * (p / n) * (1 - p / n))
        if self.error == "mean":
            return float(self.sd) / math.sqrt(n)
        return p / math.sqrt(2 * (n - 1))  # the sd of a normal sample's sd


@dataclass(frozen=True)
class Calibration:
    name: str
    source: Path
    base: Path
    fitted_run: str
    fixed: tuple[str, ...]
    seeds: tuple[int, ...]
    waves: tuple[int, ...]
    cutoff: float
    candidates: int
    stages: tuple[str, ...]
    parameters: tuple[Parameter, ...]
    targets: tuple[Summary, ...]
    held_out: tuple[Summary, ...]

    @property
    def metrics(self) -> tuple[str, ...]:
        return tuple(s.metric for s in (*self.targets, *self.held_out))

    def base_config(self, extra: dict[str, Any] | None = None) -> Config:
        return load_config(self.base, overrides=[*self.fixed, *overrides_text(extra or {})], run="reference")

    def settings(self, values: dict[str, float], base: Config) -> dict[str, Any]:
        """The config values (dotted key -> value) that put ``values`` (one per parameter) in ``base``."""
        current: dict[str, np.ndarray] = {}
        for parameter in self.parameters:
            keys = _expand(parameter.key, base)
            for key in keys:
                current.setdefault(key, np.array(_get(base, key), dtype=float))
            held, value = np.array([current[key] for key in keys]), values[parameter.name]
            if parameter.action == "key":
                held = np.full_like(held, value)
            elif parameter.action == "scale":
                held = held * value
            elif parameter.action == "shift":
                held = held + value
            else:  # spread about the subjects' mean
                mean = held.mean(axis=0)
                held = mean + value * (held - mean)
            current.update(zip(keys, held, strict=True))
        return {key: _rounded(v.tolist()) for key, v in current.items()}


def load_calibration(path: Path) -> Calibration:
    """The calibration of ``path``, checked: one ``error:`` line naming the file and key for each
    mistake, before anything runs (every design point's config is checked at its corners)."""
    spec = read_yaml(path, Wording(hint=CALIBRATION_FILE), regular_file=True)
    where = str(path)
    if not isinstance(spec, dict):
        raise InputError(f"{where}: expected a mapping of calibration keys; {CALIBRATION_FILE}")
    unknown = sorted(set(map(str, spec)) - KEYS)
    if unknown:
        raise InputError(f"{where}: unknown key {unknown[0]!r} (expected one of {', '.join(sorted(KEYS))})")
    name = str(spec.get("name") or path.stem)
    from jattn.config import RUN_NAME

    if "/" in name or not RUN_NAME.fullmatch(name):
        raise InputError(f"{where}: name {name!r}: one plain folder name under runs/")
    fitted_run = str(spec.get("fitted_run") or f"{name}-fitted")
    if "/" in fitted_run or not RUN_NAME.fullmatch(fitted_run):
        raise InputError(f"{where}: fitted_run {fitted_run!r}: one plain folder name under runs/")
    base = (path.parent / str(spec.get("config", "default.yaml"))).resolve()
    if not base.is_file():
        raise InputError(f"{where}: config: {base} is not a file")
    fixed = tuple(_strings(spec.get("set") or [], where, "set"))
    seeds = tuple(_ints(spec.get("seeds", [0, 1]), where, "seeds", low=0))
    if len(set(seeds)) != len(seeds) or not seeds:
        raise InputError(f"{where}: seeds: at least one seed, none twice")
    waves = tuple(_ints(spec.get("waves", [30, 20]), where, "waves", low=1))
    if not waves or sum(waves) * len(seeds) > MAX_DESIGN_POINTS:
        raise InputError(f"{where}: waves: at least one wave, at most {MAX_DESIGN_POINTS} runs in all "
                         "(design points x seeds)")
    cutoff = _number(spec.get("cutoff", 3.0), where, "cutoff", low=0.5, high=10.0)
    candidates = int(_number(spec.get("candidates", 20000), where, "candidates", low=100, high=1_000_000))
    stages = tuple(_strings(spec.get("stages") or list(STAGES_DEFAULT), where, "stages"))
    parameters = _parameters(spec.get("parameters"), where)
    targets = _summaries(spec.get("targets"), where, "targets")
    held_out = _summaries(spec.get("held_out") or {}, where, "held_out", allow_empty=True)
    both = {s.metric for s in targets} & {s.metric for s in held_out}
    if both:
        raise InputError(f"{where}: {sorted(both)[0]} is both a target and held out")
    calibration = Calibration(name, path, base, fitted_run, fixed, seeds, waves, cutoff, candidates, stages,
                              parameters, targets, held_out)
    _check_points(calibration, where)
    return calibration


def _check_points(calibration: Calibration, where: str) -> None:
    """The base world as a sweep (its stages, metrics and config), and the design's two extreme
    corners, load."""
    from jattn.sweep.spec import build_sweep

    build_sweep({"name": calibration.name, "set": list(calibration.fixed), "seeds": [calibration.seeds[0]],
                 "stages": list(calibration.stages), "metrics": list(calibration.metrics)},
                calibration.base, where, where)
    base = calibration.base_config()
    for parameter in calibration.parameters:
        keys = _expand(parameter.key, base)
        try:
            found = [_get(base, key) for key in keys]
        except (AttributeError, KeyError, TypeError):
            found = []
        if not found or not all(_numeric(v) for v in found):
            raise InputError(f"{where}: parameters.{parameter.name}: {parameter.key} names no number (or list "
                             "of numbers) of the config")
    for corner in (0.0, 1.0):
        values = {p.name: p.scaled(corner) for p in calibration.parameters}
        try:
            calibration.base_config(calibration.settings(values, base))
        except InputError as exc:
            end = "low" if corner == 0 else "high"
            raise InputError(f"{where}: parameters at their {end} ends: {exc}") from None


def _parameters(raw: Any, where: str) -> tuple[Parameter, ...]:
    if not isinstance(raw, dict) or not raw:
        raise InputError(f"{where}: parameters: a mapping of at least one parameter")
    parameters = []
    for name, item in raw.items():
        at = f"{where}: parameters.{name}"
        if not isinstance(item, dict):
            raise InputError(f"{at}: a mapping with range, one of {', '.join(ACTIONS)}, default and source")
        actions = [a for a in ACTIONS if a in item]
        extra = sorted(set(item) - {*ACTIONS, "range", "default", "source"})
        if len(actions) != 1 or extra:
            raise InputError(f"{at}: exactly one of {', '.join(ACTIONS)}, with range, default and source"
                             + (f" (not {extra[0]!r})" if extra else ""))
        bounds = item.get("range")
        if not (isinstance(bounds, list) and len(bounds) == 2):
            raise InputError(f"{at}: range: [low, high]")
        low, high = (_number(b, at, "range") for b in bounds)
        if not low < high:
            raise InputError(f"{at}: range: low {low} must be below high {high}")
        default = _number(item.get("default"), at, "default")
        if not low <= default <= high:
            raise InputError(f"{at}: default {default} lies outside its range [{low}, {high}]")
        if not isinstance(item.get("source"), str) or not item["source"].strip():
            raise InputError(f"{at}: source: say where the range comes from")
        parameters.append(Parameter(str(name), low, high, actions[0], str(item[actions[0]]), default,
                                    item["source"].strip()))
    return tuple(parameters)


def _summaries(raw: Any, where: str, key: str, allow_empty: bool = False) -> tuple[Summary, ...]:
    if not isinstance(raw, dict) or (not raw and not allow_empty):
        raise InputError(f"{where}: {key}: a mapping of <artifact>.<metric> to the paper's number")
    summaries = []
    for metric, item in raw.items():
        at = f"{where}: {key}.{metric}"
        if not isinstance(item, dict) or item.get("error") not in ERRORS:
            raise InputError(f"{at}: a mapping with paper, error (one of {', '.join(ERRORS)}), count and "
                             "source")
        extra = sorted(set(item) - {"paper", "error", "count", "sd", "source"})
        if extra:
            raise InputError(f"{at}: unknown key {extra[0]!r}")
        if str(metric).count(".") != 1:
            raise InputError(f"{at}: name a metric as <artifact>.<metric>")
        count = int(_number(item.get("count"), at, "count", low=2, high=1e9))
        paper = _number(item.get("paper"), at, "paper")
        sd = _number(item["sd"], at, "sd", low=0) if "sd" in item else None
        if item["error"] == "mean" and sd is None:
            raise InputError(f"{at}: error: mean needs the paper's sd")
        if item["error"] == "binomial" and not 0 < paper < 1:
            raise InputError(f"{at}: a binomial share lies strictly between 0 and 1")
        summaries.append(Summary(str(metric), paper, item["error"], count, sd, str(item.get("source", ""))))
    return tuple(summaries)


def _expand(key: str, config: Config) -> list[str]:
    if "*" not in key:
        return [key]
    head, _, tail = key.partition(".*.")
    holder = _get(config, head)
    return [f"{head}.{name}.{tail}" for name in holder] if isinstance(holder, dict) else []


def _numeric(value: Any) -> bool:
    values = value if isinstance(value, (list, tuple)) else [value]
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def _get(config: Any, dotted: str) -> Any:
    value = config
    for part in dotted.split("."):
        value = value[part] if isinstance(value, dict) else getattr(value, part)
    return value


def overrides_text(settings: dict[str, Any]) -> list[str]:
    """``settings`` as ``dotted.key=value`` overrides."""
    return [f"{key}={_text(value)}" for key, value in settings.items()]


def _rounded(value: Any) -> Any:
    """A float rounded to 6 decimals (no 0.30000000000000004 in a config), lists element-wise."""
    if isinstance(value, (list, tuple)):
        return [_rounded(v) for v in value]
    return round(float(value), 6) + 0.0  # + 0.0: no -0.0


def _text(value: Any) -> str:
    if isinstance(value, list):
        return "[" + ",".join(_text(v) for v in value) + "]"
    return repr(value)


def _strings(values: Any, where: str, key: str) -> list[str]:
    if not isinstance(values, list) or not all(isinstance(v, str) for v in values):
        raise InputError(f"{where}: {key}: a list of strings")
    return values


def _ints(values: Any, where: str, key: str, low: int) -> list[int]:
    if not isinstance(values, list) or not all(isinstance(v, int) and not isinstance(v, bool) and v >= low
                                                 for v in values):
        raise InputError(f"{where}: {key}: a list of integers of at least {low}")
    return values


def _number(value: Any, where: str, key: str, low: float = -math.inf, high: float = math.inf) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{where}: {key}: a finite number, not {str(value)[:40]!r}")
    if not low <= value <= high:
        raise InputError(f"{where}: {key}: {value} lies outside [{low}, {high}]")
    return float(value)
