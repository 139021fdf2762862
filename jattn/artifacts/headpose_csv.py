"""Head-pose samples as CSV: ``jattn export-headpose`` writes a run's, ``jattn import-headpose``
reads anyone's (e.g. head poses recorded from real people) into a ``headpose`` artifact.

``headpose.csv``: one row per episode, a header, units in the column names::

    subject,split,head_x,head_y,head_z,toy,toy_x_m,toy_y_m,toy_z_m,extraction_s,delay_estimated_s

- ``subject``: a name; ``split``: 0 her own set, 1 the independent mixed test set;
- ``head_x..z``: the extracted head pose, a unit vector in the robot frame (empty: lost);
- ``toy``: the label of the toy Nico pointed at (one of the toys file's); ``toy_*_m``: its
  position as Nico recorded it (m, robot frame);
- ``extraction_s``: when after the arm stopped the pose was taken; ``delay_estimated_s``:
  the social delay estimated for the episode (empty: none).

``headpose_toys.yaml`` beside it: ``frame`` (a sentence) and ``toys``: label -> [x, y, z] m,
the toys where Nico's survey put them (the answers a network can give). Floats are written
with 17 significant digits, so that an export read back gives the same bits.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np
import yaml

from jattn.artifacts.store import atomic_write_bytes
from jattn.core.errors import InputError

COLUMNS = ("subject", "split", "head_x", "head_y", "head_z", "toy", "toy_x_m", "toy_y_m", "toy_z_m",
           "extraction_s", "delay_estimated_s")
FRAME = ("robot frame: origin at the left camera's focal point with Nico's head and eyes at their home "
         "pose; x toward the right camera, y down, z forward toward the caregiver; metres")
UNIT_TOLERANCE = 1e-3  # |head pose| may differ from 1 by this much (rounding in other tools)


def _number(value: float) -> str:
    return "" if not math.isfinite(value) else repr(float(value))


def export(arrays: dict[str, np.ndarray], csv_path: Path, toys_path: Path) -> int:
    """Write a ``headpose`` artifact's samples as CSV and its toys as YAML; the rows written."""
    names = [str(name) for name in arrays["subject_names"]]
    toys = [str(name) for name in arrays["toy_names"]]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in range(len(arrays["subject"])):
        pose = arrays["head_pose"][row] if arrays["sample_valid"][row] else np.full(3, np.nan)
        writer.writerow([names[arrays["subject"][row]], int(arrays["split"][row]), *map(_number, pose),
                         toys[arrays["intended_toy"][row]], *map(_number, arrays["toy_position_m"][row]),
                         _number(arrays["extraction_s"][row]), _number(arrays["delay_estimated_s"][row])])
    perceived = {name: [float(v) for v in position] for name, position in zip(toys, arrays["toy_perceived_m"],
                                                                                strict=True)}
    atomic_write_bytes(csv_path, buffer.getvalue().encode())
    atomic_write_bytes(toys_path, yaml.safe_dump({"frame": FRAME, "toys": perceived}, sort_keys=False).encode())
    return len(arrays["subject"])


TRACE_COLUMNS = ("episode", "subject", "time_s", "tracked_x", "tracked_y", "tracked_z")


def export_traces(arrays: dict[str, np.ndarray], path: Path) -> int:
    """Write every episode's 10 Hz head track as Nico perceived it (empty: lost) as CSV; the
    rows written. ``episode`` is the row of ``headpose.csv`` (from 0); the simulator's truth is
    not exported (a recording has none)."""
    names = [str(name) for name in arrays["subject_names"]]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(TRACE_COLUMNS)
    starts = arrays["frame_start"]
    for episode in range(len(arrays["subject"])):
        for frame in range(starts[episode], starts[episode + 1]):
            writer.writerow([episode, names[arrays["subject"][episode]], _number(arrays["times_s"][frame]),
                             *map(_number, arrays["tracked_head_pose"][frame])])
    atomic_write_bytes(path, buffer.getvalue().encode())
    return int(starts[-1])


def read_toys(path: Path) -> tuple[list[str], np.ndarray]:
    """The toys file: labels in order and their positions (K, 3) m, finite."""
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8-sig"))  # -sig: as spreadsheets write it
    except (OSError, yaml.YAMLError, ValueError) as exc:  # ValueError: UnicodeDecodeError, a bad date
        raise InputError(f"{path}: cannot read the toys file ({str(exc).splitlines()[0]})") from None
    toys = data.get("toys") if isinstance(data, dict) else None
    if not isinstance(toys, dict) or not toys:
        raise InputError(f"{path}: needs `toys:`, a mapping of toy label -> [x, y, z] (m)")
    positions = []
    for name, position in toys.items():
        try:
            ok = (isinstance(position, list) and len(position) == 3
                  and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                          for v in position))
        except OverflowError:  # an integer beyond any float
            ok = False
        if not ok:
            shown = repr(position) if len(repr(position)) <= 80 else f"{repr(position)[:80]}..."
            raise InputError(f"{path}: toys.{name} must be [x, y, z] in m, three finite numbers, got {shown}")
        positions.append([float(v) for v in position])
    return [str(name) for name in toys], np.array(positions)


def read(csv_path: Path, toys_path: Path, minimum_own: int = 2) -> dict[str, np.ndarray]:
    """The samples of ``csv_path`` as ``headpose`` arrays, every row checked: ``InputError``
    ``FILE:LINE: ...`` naming the first problem. ``minimum_own``: own samples each subject needs."""
    toy_names, toys_m = read_toys(toys_path)
    try:
        text = csv_path.read_text(encoding="utf-8-sig")  # -sig: the byte-order mark spreadsheets write
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{csv_path}: cannot read it ({exc})") from None
    reader = _records(csv_path, text)
    header = next(reader, None)
    if header is None:
        raise InputError(f"{csv_path}:1: empty file; the header is {','.join(COLUMNS)}")
    missing = [column for column in COLUMNS if column not in header]
    if missing:
        raise InputError(f"{csv_path}:1: missing column {missing[0]!r} (the header needs {','.join(COLUMNS)})")
    at = {column: header.index(column) for column in COLUMNS}
    subjects: list[str] = []
    rows: dict[str, list] = {key: [] for key in ("subject", "split", "head_pose", "toy", "toy_m", "extraction",
                                                 "delay")}
    for line, cells in enumerate(reader, start=2):
        if not cells:
            continue
        if len(cells) != len(header):
            raise InputError(f"{csv_path}:{line}: {len(cells)} fields, the header has {len(header)}")
        number = _Cells(cells, at, f"{csv_path}:{line}")

        name = cells[at["subject"]].strip()
        if not name:
            raise InputError(f"{csv_path}:{line}: subject is empty")
        split = cells[at["split"]].strip()
        if split not in ("0", "1"):
            raise InputError(f"{csv_path}:{line}: split must be 0 (her own set) or 1 (the mixed test set), "
                             f"got {split!r}")
        toy = cells[at["toy"]].strip()
        if toy not in toy_names:
            raise InputError(f"{csv_path}:{line}: unknown toy label {toy!r} ({toys_path.name} has "
                             f"{', '.join(toy_names)})")
        head_cells = [cells[at[c]].strip() for c in ("head_x", "head_y", "head_z")]
        if all(cell == "" for cell in head_cells):
            pose = [math.nan] * 3  # lost by the tracker
        else:
            pose = [number(c) for c in ("head_x", "head_y", "head_z")]
            length = math.sqrt(sum(v * v for v in pose))
            if abs(length - 1.0) > UNIT_TOLERANCE:
                raise InputError(f"{csv_path}:{line}: the head pose is not a unit vector (length {length:.4f}; "
                                 f"tolerance {UNIT_TOLERANCE})")
        if name not in subjects:
            subjects.append(name)
        rows["subject"].append(subjects.index(name))
        rows["split"].append(int(split))
        rows["head_pose"].append(pose)
        rows["toy"].append(toy_names.index(toy))
        rows["toy_m"].append([number(c) for c in ("toy_x_m", "toy_y_m", "toy_z_m")])
        rows["extraction"].append(number("extraction_s"))
        rows["delay"].append(number("delay_estimated_s", optional=True))
    if not rows["subject"]:
        raise InputError(f"{csv_path}:2: no samples after the header")
    subject, split = np.array(rows["subject"]), np.array(rows["split"])
    head_pose = np.array(rows["head_pose"], dtype=float)
    valid = np.all(np.isfinite(head_pose), axis=1)
    for index, name in enumerate(subjects):
        own = int(np.sum(valid & (split == 0) & (subject == index)))
        if own < minimum_own:
            raise InputError(f"{csv_path}: subject {name!r} has {own} usable own samples (split 0); the "
                             f"protocols need at least {minimum_own}")
    toy = np.array(rows["toy"])
    return {"head_pose": head_pose, "sample_valid": valid, "subject": subject, "split": split,
            "intended_toy": toy, "attended_toy": np.full(len(toy), -1),  # unknown: not scored
            "toy_position_m": np.array(rows["toy_m"], dtype=float),
            "extraction_s": np.array(rows["extraction"]), "delay_estimated_s": np.array(rows["delay"]),
            "subject_names": np.array(subjects), "toy_names": np.array(toy_names), "toy_perceived_m": toys_m}


def _records(csv_path: Path, text: str):
    """The CSV records of ``text``; a malformed one (e.g. a field over csv's limit of 131,072
    characters) is an ``InputError`` at its line."""
    reader = csv.reader(io.StringIO(text))
    while True:
        try:
            cells = next(reader)
        except StopIteration:
            return
        except csv.Error as exc:
            raise InputError(f"{csv_path}:{reader.line_num}: not readable as CSV ({exc})") from None
        yield cells


class _Cells:
    """One row's numeric cells: ``cells("toy_x_m")`` is its float, or an ``InputError`` at the
    row's ``where`` (FILE:LINE); ``optional`` cells may be empty (NaN)."""

    def __init__(self, cells: list[str], at: dict[str, int], where: str):
        self.cells, self.at, self.where = cells, at, where

    def __call__(self, column: str, optional: bool = False) -> float:
        cell = self.cells[self.at[column]].strip()
        if cell == "" and optional:
            return math.nan
        try:
            value = float(cell)
        except ValueError:
            raise InputError(f"{self.where}: {column} is not a number: {cell!r}") from None
        if not math.isfinite(value):
            raise InputError(f"{self.where}: {column} must be finite, got {cell!r}")
        return value
