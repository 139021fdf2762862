"""How long the README's make targets take on a fresh clone: install included, nothing cached.

    .venv/bin/python benchmarks/bench_fresh_clone.py [--targets all,test] [--keep DIR]

Clones the committed HEAD into a new folder (``--keep DIR``, else a temporary one), runs
``make <target>`` there for each target in turn (the first one creates the virtual
environment, so its time includes the install) and writes
``benchmarks/results/fresh_clone.yaml``: the machine, and each target's wall time, exit code and
commit (targets timed by an earlier run stay), with the reference workload's time
(``benchmarks/reference_workload.py``) measured just before and just after it, and the target's
wall time as a multiple of their mean: a figure that carries from one machine to another.
``make measurements`` puts those times in docs/measurements.md and the README's table of
targets. With ``--keep`` the clone's ``runs/`` stay, to make the measurements from.
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
RESULT = ROOT / "benchmarks" / "results" / "fresh_clone.yaml"
REFERENCE = ROOT / "benchmarks" / "reference_workload.py"


def reference_s() -> float:
    """The reference workload's seconds on this machine now (``benchmarks/reference_workload.py``)."""
    done = subprocess.run([sys.executable, str(REFERENCE)], capture_output=True, text=True, check=True)
    return float(done.stdout.split()[-1])


def machine() -> dict:
    """What the times were measured on."""
    model = (
        next(
            (
                line.split(":", 1)[1].strip()
                for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")
            ),
            platform.processor(),
        )
        if Path("/proc/cpuinfo").is_file()
        else platform.processor()
    )
    memory_kb = (
        next(
            (
                int(line.split()[1])
                for line in Path("/proc/meminfo").read_text().splitlines()
                if line.startswith("MemTotal")
            ),
            0,
        )
        if Path("/proc/meminfo").is_file()
        else 0
    )
    make = subprocess.run(["make", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    return {
        "os": f"{platform.system()} {platform.release()}",
        "cpu": model,
        "cores": os.cpu_count(),
        "memory_gb": round(memory_kb / 2**20, 1),
        "python": platform.python_version(),
        "make": make,
    }


def _size_mb(folder: Path) -> int:
    files = (p for p in folder.rglob("*") if p.is_file() and not p.is_symlink())
    return round(sum(p.stat().st_size for p in files) / 2**20)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", default="all,test", help="make targets, in order (default all,test)")
    parser.add_argument("--keep", type=Path, help="clone into this (new) folder and keep it")
    args = parser.parse_args(argv)
    targets = [t for t in args.targets.split(",") if t]
    if args.keep is not None and args.keep.exists():
        print(f"error: --keep {args.keep}: already exists; name a new folder", file=sys.stderr)
        return 2
    commit = subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True, check=True
    ).stdout.strip()
    dirty = bool(
        subprocess.run(
            ["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
        ).stdout.strip()
    )
    with tempfile.TemporaryDirectory() as scratch:
        clone = args.keep or Path(scratch) / "clone"
        subprocess.run(["git", "clone", "--quiet", str(ROOT), str(clone)], check=True)
        env = {key: value for key, value in os.environ.items() if key not in ("VIRTUAL_ENV", "MAKEFLAGS")}
        times = {}
        for target in targets:
            before_s = reference_s()
            began = time.perf_counter()
            code = subprocess.run(["make", target], cwd=clone, env=env).returncode
            wall_s = time.perf_counter() - began
            reference = (before_s + reference_s()) / 2
            # The largest process make has run so far (ru_maxrss of the waited-for descendants, kB).
            peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
            times[target] = {
                "wall_s": round(wall_s, 1),
                "reference_s": round(reference, 2),
                "in_references": round(wall_s / reference, 1),
                "exit_code": code,
                "installs": not times,
                "largest_process_mb": round(peak_mb),
                "venv_mb": _size_mb(clone / ".venv"),
                "commit": commit,
                "dirty": dirty,
                "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            }
            print(f"make {target}: exit {code}, {wall_s / 60:.1f} min, {wall_s / reference:.0f} x the "
                  f"reference workload ({reference:.2f} s)", flush=True)
    # Targets measured before (another run of this script) stay, each with its own commit.
    try:
        previous = (yaml.safe_load(RESULT.read_text()) or {}).get("targets") or {}
    except (OSError, yaml.YAMLError):
        previous = {}
    record = {
        "machine": machine(),
        "note": "each target in a fresh clone, in the order given to one run of "
        "this script; `installs` marks the first, whose time includes creating the virtual "
        "environment and installing jattn",
        "targets": {**previous, **times},
    }
    RESULT.write_text(yaml.safe_dump(record, sort_keys=False))
    print(f"wrote {RESULT}")
    return 0 if all(t["exit_code"] == 0 for t in times.values()) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
