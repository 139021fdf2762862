"""Loading a config: ``load_config`` reads a file (``extends:`` bases merged underneath), applies
``--set`` overrides and stage options to the raw mapping, then builds ``Config`` from it,
coercing and checking each value against its field (type, bounds) and naming the dotted key."""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from pathlib import Path
from typing import Any, Literal

import yaml

from jattn.config.fields import INT64
from jattn.config.schema import Config, check_together
from jattn.core.errors import InputError
from jattn.core.names import RUN_NAME, RUN_NAME_RULE
from jattn.core.yaml_file import Wording, read_yaml


def load_config(path: Path, overrides: list[str] | None = None,
                seed: int | None = None, run: str | None = None,
                option_overrides: list[tuple[str, str]] | None = None) -> Config:
    """Read, override and validate a config file.

    A file may start from another with ``extends: other.yaml`` (relative to it);
    its own sections are merged over the other's, key by key.

    Args:
        path: the YAML file.
        overrides: ``dotted.key=value`` strings; values are parsed as YAML scalars.
        option_overrides: ``(option, override)`` pairs, applied after ``overrides``: a stage's
            option as the user typed it (``"--samples 3"``) and the override it stands for
            (``"babble.samples=3"``); a problem with its value is said of the option.
        seed: replaces ``run.seed`` when given.
        run: replaces ``run.name`` when given.

    Raises:
        InputError: unreadable file, malformed YAML, bad override, unknown key,
            wrong type or out-of-range value.
    """
    raw = _read(path, chain=())
    for item in overrides or []:
        _apply_override(raw, item, f"--set {item[:80] + '...' if len(item) > 80 else item!r}")
    for option, item in option_overrides or []:
        _apply_override(raw, item, option, check=True)
    if seed is not None:
        raw.setdefault("run", {})["seed"] = seed
    if run is not None:
        if not RUN_NAME.fullmatch(run):
            raise InputError(f"--run {run!r}: {RUN_NAME_RULE}")
        raw.setdefault("run", {})["name"] = run
    config = _build(Config, raw, "", path)
    check_together(config, path)
    return config


# What a config file that cannot be read is said to be: named by --config, or by a file's extends:.
_WORDING = Wording(
    hint="pass --config FILE with an existing file",
    folder="--config {path} is a folder; pass a config file, e.g. configs/default.yaml",
    missing="config file {path} not found; {hint}",
    not_utf8="{path}: not a UTF-8 text file; pass a YAML config",
    unreadable="{path}: cannot read it ({reason})",
    malformed="{path}: malformed YAML{at_line}; fix the file",
    bad_value="{path}: a value cannot be read ({reason}); fix the file",
)
_EXTENDED = dataclasses.replace(
    _WORDING,
    folder="{extended_by}: extends {path}, a folder; name a config file",
    missing="config file {path} not found (extended by {extended_by}); {hint}",
)


def _read(path: Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    """One config file as a mapping, with its ``extends: FILE`` base merged underneath."""
    # utf-8-sig: a file saved with a byte order mark reads as one without.
    if chain:
        raw = read_yaml(path, _EXTENDED, encoding="utf-8-sig", regular_file=True, extended_by=str(chain[-1]))
    else:
        raw = read_yaml(path, _WORDING, encoding="utf-8-sig", regular_file=True)
    # Only now: a file in the chain was read once already, and a path that is no file (a
    # symlink loop) cannot be resolved.
    if path.resolve() in chain:
        raise InputError(f"{path}: extends itself through {' -> '.join(map(str, chain))}")
    if raw is None:
        raise InputError(f"{path} is empty: a config needs sections; start from `extends: default.yaml` "
                         "(a path relative to the file)")
    if not isinstance(raw, dict):
        raise InputError(f"{path}: the top level must be a mapping of sections")
    base = raw.pop("extends", None)
    if base is None:
        return raw
    if not isinstance(base, str):
        raise InputError(f"{path}: extends must be a file name, got {_kind(base)}")
    return _merge(_read(path.parent / base, (*chain, path.resolve())), raw)


def _merge(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    """``top`` over ``base``, section by section (mappings merge, everything else replaces)."""
    merged = dict(base)
    for key, value in top.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def _apply_override(raw: dict[str, Any], item: str, label: str, check: bool = False) -> None:
    """Apply ``dotted.key=value`` to ``raw``; errors start with ``label`` (what the user typed).

    A key through a value that is not a section, or a section given a value that is not a
    mapping, is refused at once (a later override into it would otherwise be blamed).
    ``check``: also check the value against its key now (an option's value, said of the option).
    """
    key, sep, text = item.partition("=")
    if not sep or not key.strip():
        raise InputError(f"{label}: expected dotted.key=value")
    try:
        value = yaml.safe_load(text) if text.strip() else None
    except yaml.YAMLError as exc:
        raise InputError(f"{label}: the value is not valid YAML") from exc
    except RecursionError:  # lists or mappings nested deeper than PyYAML's parser recurses
        raise InputError(f"{label}: the value is nested too deeply; give a number, a string or a "
                         "flat list") from None
    except ValueError as exc:  # YAML, but no value (a date out of range, an int of 4300+ digits)
        raise InputError(f"{label}: the value cannot be read ({str(exc).split(';')[0]})") from None
    parts = key.strip().split(".")
    schema = _schema_at(parts, label)
    if schema is not None:
        hint, bounds = schema
        if (dataclasses.is_dataclass(hint) or typing.get_origin(hint) is dict) and not isinstance(value, dict):
            example = (f"{key.strip()}.{dataclasses.fields(hint)[0].name}" if dataclasses.is_dataclass(hint)
                       else f"{key.strip()}.NAME")
            raise InputError(f"{label}: {key.strip()} is a section; set one of its keys, e.g. {example}=...")
        if check:
            _coerce(hint, value, key.strip(), label, bounds)
    node = raw
    for depth, part in enumerate(parts[:-1]):
        child = node.setdefault(part, {})
        if not isinstance(child, dict):
            raise InputError(f"{label}: {'.'.join(parts[:depth + 1])} is not a section")
        node = child
    node[parts[-1]] = value


def _schema_at(parts: list[str], label: str) -> tuple[Any, Any] | None:
    """The type and bounds of the key ``parts`` in ``Config``; None where a part is unknown (the
    build names it, with the known keys). A part below a plain value is refused at once."""
    hint, bounds = Config, {}
    for depth, part in enumerate(parts):
        if typing.get_origin(hint) in (typing.Union, types.UnionType):
            hint = next(a for a in typing.get_args(hint) if a is not type(None))
        if dataclasses.is_dataclass(hint):
            fields = {f.name: f for f in dataclasses.fields(hint)}
            if part not in fields:
                return None
            hint, bounds = typing.get_type_hints(hint)[part], fields[part].metadata
        elif typing.get_origin(hint) is dict:
            hint, bounds = typing.get_args(hint)[1], {}
        else:
            raise InputError(f"{label}: {'.'.join(parts[:depth])} is not a section")
    return hint, bounds


def _build(cls: type, data: Any, where: str, path: Path) -> Any:
    """Recursively build dataclass ``cls`` from ``data``, checking keys, types and ranges."""
    label = where or "the top level"
    if not isinstance(data, dict):
        raise InputError(f"{path}: {label} must be a mapping, got {_kind(data)}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise InputError(
            f"{path}: unknown key {_join(where, str(unknown[0]))} (known: {', '.join(sorted(fields))})"
        )
    values = {}
    for name, spec in fields.items():
        key = _join(where, name)
        if name not in data:
            if spec.default is dataclasses.MISSING and spec.default_factory is dataclasses.MISSING:
                raise InputError(f"{path}: missing key {key}")
            continue
        values[name] = _coerce(hints[name], data[name], key, path, spec.metadata)
    return cls(**values)


def _coerce(hint: Any, value: Any, key: str, path: Path, bounds: Any) -> Any:
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if dataclasses.is_dataclass(hint):
        return _build(hint, value, key, path)
    if origin is Literal:
        if value not in args:
            choices = ", ".join(map(str, args))
            raise InputError(f"{path}: {key} must be one of {choices}, got {_echo(value)}")
        return value
    if origin is dict:
        if not isinstance(value, dict):
            raise InputError(f"{path}: {key} must be a mapping, got {_kind(value)}")
        return {str(k): _coerce(args[1], v, _join(key, str(k)), path, {}) for k, v in value.items()}
    if origin is tuple:
        if not isinstance(value, list):
            raise InputError(f"{path}: {key} must be a list, got {_kind(value)}")
        if "length" in bounds and len(value) != bounds["length"]:
            raise InputError(f"{path}: {key} must have {bounds['length']} items, got {len(value)}")
        if len(value) < bounds.get("min_length", 0):
            raise InputError(f"{path}: {key} must have at least {bounds['min_length']} item(s)")
        return tuple(_coerce(args[0], item, f"{key}[{i}]", path, bounds) for i, item in enumerate(value))
    if origin in (typing.Union, types.UnionType):
        return _scalar(next(a for a in args if a is not type(None)), value, key, path, bounds)
    return _scalar(hint, value, key, path, bounds)


def _scalar(hint: type, value: Any, key: str, path: Path, bounds: Any) -> Any:
    if hint is bool:
        ok = isinstance(value, bool)
    elif hint is int:
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif hint is float:
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        try:
            value = float(value) if ok else value
        except OverflowError:  # an integer beyond any float
            raise InputError(f"{path}: {key} must be a finite number, got {_shown(value)}") from None
    elif hint is str:
        ok = isinstance(value, str)
    else:  # pragma: no cover - a schema bug, not user input
        raise TypeError(f"unsupported config type {hint} for {key}")
    if not ok:
        raise InputError(f"{path}: {key} must be {hint.__name__}, got {_kind(value)} {_echo(value)}")
    if hint is float and not math.isfinite(value):
        raise InputError(f"{path}: {key} must be a finite number, got {'NaN' if value != value else value}")
    if hint in (int, float):
        # Every int key must also fit numpy's int64, whatever its own bounds.
        limits = {"ge": INT64[0], "le": INT64[1], **bounds} if hint is int else bounds
        for name, test, word in (("ge", value.__ge__, ">="), ("gt", value.__gt__, ">"),
                                 ("le", value.__le__, "<="), ("lt", value.__lt__, "<")):
            if name in limits and not test(limits[name]):
                raise InputError(f"{path}: {key} must be {word} {limits[name]}, got {_shown(value)}")
    return value


def _shown(value: float) -> str:
    """A number for a message: an integer too long to print as its count of digits."""
    if isinstance(value, int) and abs(value) >= 10**30:
        return f"an integer of {int(math.log10(abs(value))) + 1} digits"
    return str(value)


def _echo(value: Any, limit: int = 60) -> str:
    """A value as an error line shows it: its repr, cut to ``limit`` characters (a mapping nested
    a thousand deep, or a list of a million items, is not echoed whole)."""
    try:
        text = repr(value)
    except RecursionError:
        text = "<nested too deeply to show>"
    return text if len(text) <= limit else text[:limit] + "..."


def _join(where: str, name: str) -> str:
    return f"{where}.{name}" if where else name


def _kind(value: Any) -> str:
    return {dict: "a mapping", list: "a list", type(None): "nothing"}.get(type(value), type(value).__name__)
