"""Where `make all`'s time goes: every stage at its config's size, one process each (not a test).

    .venv/bin/python benchmarks/profile_stages.py [--config configs/default.yaml] [--run profile]

Runs the pipeline's stages in order into a fresh runs/<run>/, each in a subprocess under
cProfile with ``--jobs 1`` (so that the profile sees all of the stage's work), and prints per
stage its wall time, how its CPU time divides between

- rendering: PyBullet's renderer and Nico's camera sensor (``world/sensor.py``, the scene's
  render calls),
- perception: finding balls and faces in the images, stereo, head pose, the statistical
  tracker (``jattn/perception``, ``robot/face.py``, OpenCV's calls from them),
- learning: fitting and querying models (``jattn/learning``, scikit-learn, SciPy),
- other: everything else (the simulation's bookkeeping, episodes, evaluation, I/O, drawing),

and its peak memory (the subprocess's maximum resident set). A built-in function's time goes
to the category of whoever called it. cProfile's own overhead inflates Python-heavy code by
some tens of per cent, so the walls here are above `make all`'s; the shares are what to read.
The table is also written to runs/<run>/profile.md.
"""

from __future__ import annotations

import argparse
import os
import pstats
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

STAGES = (("babble", False), ("train-reach", False), ("point", False), ("reach-curve", True),
          ("collect-headpose", True), ("train-rbfn", False), ("evaluate", True), ("compare-learners", True),
          ("render", False))  # (command, takes --jobs)
CATEGORIES = ("rendering", "perception", "learning", "other")
RENDER_FUNCTIONS = {"render", "render_view", "window_view", "observer_image", "_padded", "_noise"}


def category(filename: str, function: str) -> str | None:
    """The category of a Python function's own time; None for a built-in (its caller decides)."""
    path = filename.replace(os.sep, "/")
    if filename == "~":
        return "rendering" if "getCameraImage" in function else None
    if path.endswith("jattn/world/sensor.py") or (path.endswith("jattn/world/scene.py")
                                                   and function in RENDER_FUNCTIONS):
        return "rendering"
    if "/jattn/perception/" in path or path.endswith("jattn/robot/face.py"):
        return "perception"
    if "/jattn/learning/" in path or "/sklearn/" in path or "/scipy/" in path:
        return "learning"
    return "other"


def shares(profile: Path) -> dict[str, float]:
    """Seconds of CPU time per category in one cProfile output."""
    stats = pstats.Stats(str(profile)).stats
    seconds = dict.fromkeys(CATEGORIES, 0.0)
    for (filename, _, function), (_, _, own_s, _, callers) in stats.items():
        kind = category(filename, function)
        if kind is not None:
            seconds[kind] += own_s
            continue
        by_caller = {caller: record[2] for caller, record in callers.items()}
        total = sum(by_caller.values())
        for (caller_file, _, caller_function), caller_s in by_caller.items():
            kind = category(caller_file, caller_function) or "other"
            seconds[kind] += own_s * (caller_s / total if total else 1 / len(by_caller))
        if not by_caller:
            seconds["other"] += own_s
    return seconds


def run_stage(command: list[str], profile: Path) -> tuple[float, float]:
    """Wall seconds and peak memory (MB) of one profiled subprocess."""
    began = time.perf_counter()
    child = subprocess.Popen([sys.executable, "-m", "cProfile", "-o", str(profile), "-m", "jattn", *command])
    _, status, usage = os.wait4(child.pid, 0)
    wall_s = time.perf_counter() - began
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"error: `jattn {' '.join(command)}` failed")
    return wall_s, usage.ru_maxrss / 1024  # Linux: KB


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/default.yaml")
    parser.add_argument("--run", default="profile")
    args = parser.parse_args()
    shutil.rmtree(Path("runs") / args.run, ignore_errors=True)
    rows = []
    header = "| stage | wall (1 process, profiled) | rendering | perception | learning | other | peak memory |"
    lines = [header, "|---|---|---|---|---|---|---|"]
    print(header)
    with tempfile.TemporaryDirectory() as folder:
        for stage, parallel in STAGES:
            command = [stage, "--config", args.config, "--run", args.run, "--quiet"]
            command += ["--jobs", "1"] if parallel else []
            profile = Path(folder) / f"{stage}.prof"
            wall_s, peak_mb = run_stage(command, profile)
            seconds = shares(profile)
            cpu_s = sum(seconds.values())
            row = (f"| {stage} | {wall_s:.0f} s | " + " | ".join(f"{100 * seconds[k] / cpu_s:.0f}%"
                                                               for k in CATEGORIES) + f" | {peak_mb:.0f} MB |")
            rows.append((stage, wall_s, seconds))
            lines.append(row)
            print(row, flush=True)
    total_s = sum(wall for _, wall, _ in rows)
    every = {k: sum(seconds[k] for _, _, seconds in rows) for k in CATEGORIES}
    cpu_s = sum(every.values())
    summary = (f"| all | {total_s:.0f} s | " + " | ".join(f"{100 * every[k] / cpu_s:.0f}%" for k in CATEGORIES)
               + " | |")
    lines.append(summary)
    print(summary)
    out = Path("runs") / args.run / "profile.md"
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
