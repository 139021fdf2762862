"""``docs/measurements.md``: every measured figure the README and the docs cite, in one place,
made from the artifacts (``make measurements``) and never typed.

    python -m jattn.figures.measurements [--check]

Its sources are the default run's artifact headers and ``report.md`` (``runs/default/``), the
two sweeps around it (``runs/seeds/``, ``runs/caregiver/``) and the committed benchmark results
(``benchmarks/results/*.yaml``). The page ends with the sha256 of every source it read, and the
README's generated blocks (the set-up commands' times, the results, the make targets) are
rewritten between their markers from the same sources. ``--check`` (``make docs-check``) fails
when a source on this machine is not the one the page was made from: the page is older than
the artifacts. Nothing here
computes a result: it formats what the stages and benchmarks recorded.
"""

from __future__ import annotations

import hashlib
import re
import sys
from pathlib import Path
from typing import Any

import yaml

from jattn.figures.report import load_paper

ROOT = Path(__file__).resolve().parents[2]
PAGE = Path("docs/measurements.md")
README = Path("README.md")
RUN = Path("runs/default")
STAGE_HEADERS = (
    "babble",
    "reach_model",
    "pointing",
    "reach_curve",
    "headpose",
    "rbfn",
    "evaluation",
    "learners",
    "learners_tuning",
    "active",
)
SWEEPS = {"seeds": Path("runs/seeds/sweep.yaml"), "caregiver": Path("runs/caregiver/sweep.yaml")}
BENCHMARKS = Path("benchmarks/results")
FRESH_CLONE = BENCHMARKS / "fresh_clone.yaml"
SOURCES_MARK = "<!-- sources: the files this page was made from, and their sha256 -->"
# README blocks this writes: <!-- measurements:NAME --> ... <!-- /measurements:NAME -->
BLOCK = re.compile(r"(<!-- measurements:(\w+) -->\n)(.*?)(<!-- /measurements:\2 -->)", re.S)

# The make targets of the README's table: target, what it makes, in `make all`, and where its
# time comes from (a fresh clone's make, a stage's compute time, or a sweep's wall time).
TARGETS = (
    (
        "all",
        "the pipeline into `runs/default/`: every artifact, Figs 2 and 4-8, `report.md`",
        True,
        ("clone", "all"),
    ),
    ("test", "pytest (the ci pipeline end to end included), ruff, import contracts", False, ("clone", "test")),
    ("fig8", "Fig. 8's race alone (`learners.npz`, `figures/fig8*.png`)", True, ("stage", "learners")),
    ("figures", "every figure of `make all`, with what they are drawn from", True, None),
    (
        "active",
        "Nico chooses toys and when to stop (`active.*`, `figures/active_curve.png`)",
        False,
        ("clone", "active"),
    ),
    (
        "tune-learners",
        "the same parameter search for every learner (`learners_tuning.*`)",
        False,
        ("stage", "learners_tuning"),
    ),
    ("video", "films of episodes (`videos/*.mp4`)", False, None),
    ("seeds", "the pipeline over seeds 0-4 (`runs/seeds/`)", False, ("sweep", "seeds")),
    (
        "sensitivity",
        "each invented caregiver parameter varied alone (`runs/caregiver/`)",
        False,
        ("sweep", "caregiver"),
    ),
    ("measurements", "docs/measurements.md and the README's tables, from the artifacts", False, None),
    (
        "docs-check",
        "fails when docs/measurements.md is older than its sources, or a doc names a missing command",
        False,
        None,
    ),
    ("bench", "speed of rendering, perception, reaching, attention", False, None),
    ("clean", "removes `runs/<run>/`", False, None),
)


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def candidate_sources(root: Path) -> list[Path]:
    """Every file this page reads, relative to ``root``, that exists there."""
    paths = [RUN / f"{name}.yaml" for name in STAGE_HEADERS] + [RUN / "report.md", *SWEEPS.values()]
    paths += sorted(p.relative_to(root) for p in (root / BENCHMARKS).glob("*.yaml"))
    return [p for p in paths if (root / p).is_file()]


def _read(root: Path, path: Path) -> Any:
    try:
        return yaml.safe_load((root / path).read_text())
    except (OSError, yaml.YAMLError):
        return None


class _Sources:
    """The sources found under ``root``, read once."""

    def __init__(self, root: Path):
        self.root = root
        self.paths = candidate_sources(root)
        self.headers = {
            name: _read(root, RUN / f"{name}.yaml")
            for name in STAGE_HEADERS
            if RUN / f"{name}.yaml" in self.paths
        }
        self.sweeps = {name: _read(root, path) for name, path in SWEEPS.items() if path in self.paths}
        self.clone = _read(root, FRESH_CLONE) if FRESH_CLONE in self.paths else None

    def metric(self, artifact: str, key: str) -> Any:
        header = self.headers.get(artifact) or {}
        return (header.get("metrics") or {}).get(key)


def _pct(value: Any) -> str:
    return "n/a" if value is None else f"{100 * value:.1f}%"


def _num(value: Any, digits: int = 2, unit: str = "") -> str:
    return "n/a" if value is None else f"{value:.{digits}f}{unit}"


def _ci(s: _Sources, artifact: str, key: str, interval: str | None = None) -> str:
    """A rate with its interval (``<interval>_ci_low`` / ``_ci_high``, by default ``<key>_ci_*``)."""
    value = s.metric(artifact, key)
    low, high = (s.metric(artifact, f"{interval or key}_ci_{end}") for end in ("low", "high"))
    if value is None:
        return "not measured"
    if low is not None and high is not None:
        return f"{_pct(value)} [{100 * low:.1f}, {100 * high:.1f}]"
    return _pct(value)


def _over_seeds(s: _Sources, metric: str, unit: str = "%") -> str:
    summary = s.sweeps.get("seeds")
    stats = ((summary or {}).get("over_seeds") or {}).get(metric) if summary else None
    if not stats or stats.get("mean") is None:
        return "`make seeds`"

    def fmt(v: float) -> str:
        return f"{100 * v:.1f}" if unit == "%" else f"{v:.2f}"

    cell = f"{fmt(stats['mean'])}{'%' if unit == '%' else unit if unit == '°' else ''}"
    if stats.get("ci_low") is not None:
        cell += f" [{fmt(stats['ci_low'])}, {fmt(stats['ci_high'])}]"
    if stats.get("min") is not None:
        cell += f", {fmt(stats['min'])}-{fmt(stats['max'])}"
    return cell


def _pair(s: _Sources, artifact: str, keys: tuple[str, ...], digits: int = 2, unit: str = "") -> str:
    """Several of an artifact's metrics, ``a / b`` and the unit."""
    return " / ".join(_num(s.metric(artifact, key), digits) for key in keys) + unit


def _run_seed(s: _Sources) -> str:
    return str((s.headers.get("evaluation") or {}).get("seed", "?"))


def _sweep_seeds(s: _Sources) -> str:
    seeds = ((s.sweeps.get("seeds") or {}).get("sweep") or {}).get("seeds")
    return f"seeds {min(seeds)}-{max(seeds)}" if seeds else "over seeds"


def _minutes(seconds: float | None) -> str:
    if seconds is None:
        return "not measured"
    return f"{seconds / 60:.0f} min" if seconds >= 90 else f"{seconds:.0f} s"


# --- the README's blocks ---------------------------------------------------------------------


def results_block(s: _Sources) -> str:
    """The README's short table: the paper's numbers beside the default run's and the spread."""
    paper = load_paper()
    rows = [
        (
            "same-subject recognition (80/20)",
            _pct(paper["same_subject_accuracy"]),
            _ci(s, "evaluation", "same_subject_accuracy"),
            _over_seeds(s, "evaluation.same_subject_accuracy"),
        ),
        (
            "cross-subject recognition",
            _pct(paper["cross_subject_accuracy"]),
            _ci(s, "evaluation", "cross_subject_accuracy"),
            _over_seeds(s, "evaluation.cross_subject_accuracy"),
        ),
        (
            "mixed, five people (100/100)",
            _pct(paper["mixed_accuracy"]),
            _ci(s, "evaluation", "mixed_accuracy"),
            _over_seeds(s, "evaluation.mixed_accuracy"),
        ),
        (
            "closed loop, her own network",
            "not reported",
            _ci(s, "evaluation", "closed_loop_success_rate", "closed_loop_success"),
            _over_seeds(s, "evaluation.closed_loop_success_rate"),
        ),
        (
            "social delay, mean / sd (s)",
            f"{paper['social_delay_mean_s']:.2f} / {paper['social_delay_sd_s']:.2f}",
            f"{_num(s.metric('headpose', 'delay_mean_s'))} / {_num(s.metric('headpose', 'delay_sd_s'))}",
            f"{_over_seeds(s, 'headpose.delay_mean_s', 's')} / {_over_seeds(s, 'headpose.delay_sd_s', 's')}",
        ),
        (
            "pointing error, median",
            "not reported",
            _num(s.metric("pointing", "pointing_error_deg_median"), 2, "°"),
            _over_seeds(s, "pointing.pointing_error_deg_median", "°"),
        ),
    ]
    lines = [
        f"| | paper | this run (seed {_run_seed(s)}) [95%] | {_sweep_seeds(s)}: mean [95%], range |",
        "|---|---|---|---|",
    ]
    lines += [f"| {' | '.join(row)} |" for row in rows]
    return "\n".join(lines) + "\n"


def commands_block(s: _Sources) -> str:
    """The README's two set-up commands with their times."""

    def took(target: str) -> str:
        entry = ((s.clone or {}).get("targets") or {}).get(target) or {}
        if entry.get("exit_code") != 0:
            return "not timed yet"
        cores = ((s.clone or {}).get("machine") or {}).get("cores")
        return (
            _minutes(entry["wall_s"])
            + (f" on {cores} cores" if cores else "")
            + (", install included" if entry.get("installs") else "")
        )

    return (
        "```bash\n"
        f"make all    # {took('all')}: creates .venv, runs the paper's experiment -> runs/default/\n"
        f"make test   # {took('test')}: pytest, ruff and the import contracts\n```\n"
    )


def targets_block(s: _Sources) -> str:
    """The README's table of make targets, with the time each took where one was measured."""
    lines = ["| target | makes | time | in `make all` |", "|---|---|---|---|"]
    for target, makes, in_all, timing in TARGETS:
        lines.append(f"| `make {target}` | {makes} | {_time(s, timing)} | {'yes' if in_all else 'no'} |")
    return "\n".join(lines) + "\n"


def _time(s: _Sources, timing: tuple[str, str] | None) -> str:
    if timing is None:
        return "-"
    kind, name = timing
    if kind == "clone":  # a fresh clone's `make <target>`, the first one installing
        entry = ((s.clone or {}).get("targets") or {}).get(name)
        if not entry or entry.get("exit_code") != 0:
            return "not measured"
        return _minutes(entry["wall_s"]) + (", install included" if entry.get("installs") else "")
    if kind == "stage":  # the stage's own compute, within `make all`
        wall_s = (s.headers.get(name) or {}).get("compute_wall_s")
        return "not measured" if wall_s is None else f"{_minutes(wall_s)} (its stage)"
    wall_s = (s.sweeps.get(name) or {}).get("wall_s")  # the sweep's whole wall time
    return "not measured" if wall_s is None else f"{_minutes(wall_s)} (the sweep)"


# --- the page ---------------------------------------------------------------------------------


def page(s: _Sources) -> str:
    parts = [
        _intro(s),
        "## The paper's numbers beside this run's\n\n" + results_block(s),
        _time_section(s),
        _arm_section(s),
        _headpose_section(s),
        _report_section(s),
        _envs_section(s),
        _sb3_section(s),
        _sources_section(s),
    ]
    return "\n\n".join(part.rstrip() for part in parts) + "\n"


def _intro(s: _Sources) -> str:
    header = s.headers.get("evaluation") or {}
    git = header.get("git") or {}
    versions = header.get("versions") or {}
    made = (
        f"The default run (`runs/default/`, `configs/default.yaml`, seed {_run_seed(s)}) was made at code "
        f"`{str(git.get('commit', 'unknown'))[:7]}`{' with uncommitted changes' if git.get('dirty') else ''}, "
        f"{header.get('created_utc', 'at an unrecorded time')}"
        + (
            ", with " + ", ".join(f"{name} {version}" for name, version in versions.items() if version)
            if versions
            else ""
        )
        + "."
        if header
        else "No default run was found when this page was made: `make all`."
    )
    machine = (s.clone or {}).get("machine")
    where = (
        f" Times were measured on {machine['cores']} cores ({machine['cpu']}), {machine['memory_gb']} GB of "
        f"memory, {machine['os']}, {machine['make']}."
        if machine
        else ""
    )
    return (
        "# Measurements\n\nEvery measured figure of this project, made by `make measurements` from the "
        "artifacts and benchmark results listed at the end, not typed: rerun it after `make all` (and the "
        "sweeps). Intervals are 95%: over re-splits or trials within the run, over seeds in the seeds "
        "column. " + made + where
    )


def _time_section(s: _Sources) -> str:
    lines = [
        "## Time",
        "",
        "Each stage's compute (wall time, from its inputs loaded to its artifact written; "
        "`compute_wall_s` in its header), as it ran: the stages of `make all` two at a time, the others alone:",
        "",
        "| stage artifact | compute |",
        "|---|---|",
    ]
    for name, header in s.headers.items():
        lines.append(f"| `{name}` | {_minutes((header or {}).get('compute_wall_s'))} |")
    lines += [
        "",
        "The README's targets, on a fresh clone (`benchmarks/bench_fresh_clone.py`; the first "
        "target includes creating the virtual environment and installing):",
        "",
        targets_block(s),
    ]
    sizes = [
        (name, entry)
        for name, entry in ((s.clone or {}).get("targets") or {}).items()
        if entry.get("venv_mb") is not None
    ]
    if sizes:
        lines += [
            "",
            "Memory and disk on the same clone: "
            + "; ".join(
                f"`make {name}`: its largest process {entry['largest_process_mb']} MB, the virtual "
                f"environment {entry['venv_mb']} MB"
                for name, entry in sizes
            )
            + ".",
        ]
    return "\n".join(lines)


def _arm_section(s: _Sources) -> str:
    m = s.metric
    rows = [
        (
            "babbled hand located by stereo, error median / p95 / max",
            f"{_num(m('babble', 'hand_error_mm_median'))} / {_num(m('babble', 'hand_error_mm_p95'))} / "
            f"{_num(m('babble', 'hand_error_mm_max'))} mm",
        ),
        ("babbling: kept samples located from a partly hidden mitten's rim", _pct(m("babble", "partial_rate"))),
        (
            "babbling: poses no look found the hand in / redrawn for a collision",
            f"{_pct(m('babble', 'lost_rate'))} / {_pct(m('babble', 'collision_rate'))}",
        ),
        (
            "forward model chosen by 5-fold CV; its CV rms error",
            f"`{m('reach_model', 'model_family')}`, {_num(m('reach_model', 'cv_rmse_mm'), 1)} mm",
        ),
        (
            "forward model on fresh poses (simulator), median / p95",
            _pair(s, "reach_model", ("fk_error_mm_median", "fk_error_mm_p95"), 1, " mm"),
        ),
        (
            "Nico's held-out error where pointing ends (`edge_rmse_mm`); pointing support",
            f"{_num(m('reach_model', 'edge_rmse_mm'), 1)} mm; {m('reach_model', 'pointing_support')}",
        ),
        (
            "analytic Jacobian against finite differences (relative)",
            "n/a"
            if m("reach_model", "jacobian_rel_error") is None
            else f"{m('reach_model', 'jacobian_rel_error'):.1e}",
        ),
        (
            "reaching, final error median / p95: visual feedback / model only",
            _pair(s, "pointing", ("reach_error_mm_median", "reach_error_mm_p95"), 1, " mm; ")
            + f"{_num(m('pointing', 'reach_error_mm_median_open_loop'), 1)} / "
            f"{_num(m('pointing', 'reach_error_mm_p95_open_loop'), 1)} mm",
        ),
        (
            "PyBullet's IK on the true kinematics, same targets, median / p95",
            _pair(s, "pointing", ("peer_ik_error_mm_median", "peer_ik_error_mm_p95"), 1, " mm"),
        ),
        (
            "pointing error, median / max: visual feedback / model only",
            _pair(s, "pointing", ("pointing_error_deg_median", "pointing_error_deg_max"), 2, "°; ")
            + f"{_num(m('pointing', 'pointing_error_deg_median_open_loop'))} / "
            f"{_num(m('pointing', 'pointing_error_deg_max_open_loop'))}°",
        ),
        ("toys an observer reads from the arm", _pct(m("pointing", "pointing_toy_accuracy"))),
        (
            "elbow cut: far targets / reachable targets",
            f"{_pct(m('pointing', 'elbow_cut_rate_far'))} / {_pct(m('pointing', 'elbow_cut_rate_reachable'))}",
        ),
    ]
    curve = [
        (
            n,
            m("reach_curve", f"fk_error_mm_median_at_{n}"),
            m("reach_curve", f"reach_error_mm_median_at_{n}"),
            m("reach_curve", f"reach_error_mm_median_open_loop_at_{n}"),
        )
        for n in (15, 30, 60, 120, 240, 480)
    ]
    lines = [
        "## Arm: babbling, the forward model, reaching and pointing",
        "",
        "| what | measured |",
        "|---|---|",
        *(f"| {a} | {b} |" for a, b in rows),
        "",
    ]
    if any(row[1] is not None for row in curve):
        lines += [
            "The reach curve (`jattn reach-curve`: medians over 3 babbling seeds):",
            "",
            "| babbled samples | forward model (mm) | reaching, feedback (mm) | reaching, model only (mm) |",
            "|---|---|---|---|",
        ]
        lines += [f"| {n} | {_num(a, 1)} | {_num(b, 1)} | {_num(c, 1)} |" for n, a, b, c in curve]
    return "\n".join(lines)


def _headpose_section(s: _Sources) -> str:
    m = s.metric
    rows = [
        (
            "head-pose error against the simulator, rms / median",
            _pair(s, "headpose", ("headpose_error_deg_rms", "headpose_error_deg_median"), 2, "°"),
        ),
        (
            "the tracker's frame-to-frame jitter, her head not turning",
            f"{_num(m('headpose', 'headpose_jitter_deg_rms'))}° rms",
        ),
        (
            "social delay estimated, mean / sd (simulated truth)",
            f"{_num(m('headpose', 'delay_mean_s'))} / {_num(m('headpose', 'delay_sd_s'))} s "
            f"({_num(m('headpose', 'delay_mean_true_s'))} / {_num(m('headpose', 'delay_sd_true_s'))})",
        ),
        (
            "delay per episode: median error / not estimated",
            f"{_num(m('headpose', 'delay_error_s_median'))} s / "
            f"{_pct(m('headpose', 'delay_unestimated_rate'))}",
        ),
        (
            "her head turns: peak speed / duration, median",
            f"{_num(m('headpose', 'head_peak_speed_deg_s_median'), 0)}°/s / "
            f"{_num(m('headpose', 'head_turn_s_median'))} s",
        ),
        (
            "toy positions Nico recorded, error median / p95",
            f"{_num(m('headpose', 'toy_position_error_mm_median'), 1)} / "
            f"{_num(m('headpose', 'toy_position_error_mm_p95'), 1)} mm",
        ),
        ("label noise (she looked elsewhere than Nico pointed)", _pct(m("headpose", "label_noise_rate"))),
        ("collection speed, rendered tracking (times real time)", _num(m("headpose", "realtime_factor"), 1)),
    ]
    return "\n".join(
        [
            "## Head pose and the social delay (`jattn collect-headpose`)",
            "",
            "| what | measured |",
            "|---|---|",
            *(f"| {a} | {b} |" for a, b in rows),
        ]
    )


def _report_section(s: _Sources) -> str:
    path = s.root / RUN / "report.md"
    if RUN / "report.md" not in s.paths:
        return "## The run's report\n\nNot made in this copy: `make all` writes `runs/default/report.md`."
    text = path.read_text()
    text = text.split("\n## Figures", 1)[0]  # the figures live in the run folder, not in docs/
    body = text.split("\n", 1)[1] if text.startswith("# ") else text
    body = re.sub(r"^(#+) ", lambda match: "#" + match.group(1) + " ", body, flags=re.M)
    return (
        "## The run's report\n\n`runs/default/report.md` as `make all` wrote it (its figures are in "
        "`runs/default/figures/`):\n" + body
    )


def _sb3_section(s: _Sources) -> str:
    rows = []
    for path in s.paths:
        if path.parent == BENCHMARKS and path.name.startswith("sb3_"):
            record = _read(s.root, path) or {}
            for row in record.get("rows") or []:
                if row.get("steps") == record.get("steps"):
                    rows.append(
                        (
                            record.get("steps"),
                            record.get("seed"),
                            row.get("events"),
                            row.get("sb3_accuracy"),
                            row.get("project_accuracy"),
                            record.get("wall_s"),
                        )
                    )
    if not rows:
        return "## An off-the-shelf learner on GazeFollowing-v0\n\nNot measured: `benchmarks/bench_sb3.py`."
    lines = [
        "## An off-the-shelf learner on GazeFollowing-v0",
        "",
        "Stable-baselines3's DQN against the project's SARSA learner on `configs/ci.yaml` (chance 1 in 6; "
        "`benchmarks/bench_sb3.py`, `benchmarks/results/sb3_*.yaml`, docs/envs.md):",
        "",
        "| env steps | seed | gaze events | SB3 DQN | project's SARSA | wall |",
        "|---|---|---|---|---|---|",
    ]
    lines += [
        f"| {steps:,} | {seed} | {events:,} | {_pct(a)} | {_pct(b)} | {_minutes(wall)} |"
        for steps, seed, events, a, b, wall in sorted(rows)
    ]
    return "\n".join(lines)


def _envs_section(s: _Sources) -> str:
    record = _read(s.root, BENCHMARKS / "envs.yaml") if BENCHMARKS / "envs.yaml" in s.paths else None
    if not record:
        return "## The Gymnasium environments' speed\n\nNot measured: `benchmarks/bench_envs.py`."
    lines = [
        "## The Gymnasium environments' speed",
        "",
        f"Random actions on `{record.get('config')}`, the clock started after the world is built "
        "(`benchmarks/bench_envs.py`, `benchmarks/results/envs.yaml`, docs/envs.md):",
        "",
        "| environment | steps/s |",
        "|---|---|",
    ]
    lines += [f"| {name} | {rate:,.1f} |" for name, rate in (record.get("steps_per_s") or {}).items()]
    return "\n".join(lines)


def _sources_section(s: _Sources) -> str:
    listing = {str(path): sha256(s.root / path) for path in s.paths}
    return "## Sources\n\n" + SOURCES_MARK + "\n```yaml\n" + yaml.safe_dump(listing, sort_keys=True) + "```"


def recorded_sources(text: str) -> dict[str, str]:
    """The source -> sha256 listing a page ends with ({} when it has none)."""
    _, mark, rest = text.partition(SOURCES_MARK)
    if not mark:
        return {}
    block = rest.split("```yaml\n", 1)[-1].split("```", 1)[0]
    loaded = yaml.safe_load(block) or {}
    return {str(k): str(v) for k, v in loaded.items()} if isinstance(loaded, dict) else {}


def write(root: Path = ROOT) -> list[Path]:
    """Write the page and the README's blocks from the sources under ``root``."""
    sources = _Sources(root)
    (root / PAGE).write_text(page(sources))
    readme = root / README
    blocks = {
        "commands": commands_block(sources),
        "results": results_block(sources),
        "targets": targets_block(sources),
    }
    text = readme.read_text()
    readme.write_text(
        BLOCK.sub(
            lambda match: match.group(1) + blocks.get(match.group(2), match.group(3)) + match.group(4), text
        )
    )
    return [root / PAGE, readme]


def check(root: Path = ROOT) -> list[str]:
    """Why the page is older than its sources on this machine ([] when it is not)."""
    page_path = root / PAGE
    if not page_path.is_file():
        return [f"{PAGE} is missing: run `make measurements`"]
    recorded = recorded_sources(page_path.read_text())
    problems = []
    for path in candidate_sources(root):
        if str(path) not in recorded:
            problems.append(f"{path} exists but {PAGE} was not made from it")
        elif sha256(root / path) != recorded[str(path)]:
            problems.append(f"{path} changed after {PAGE} was made")
    for name in recorded:
        if Path(name).parent == BENCHMARKS and not (root / name).is_file():
            problems.append(f"{PAGE} was made from {name}, which is gone")
    return problems


def main(argv: list[str]) -> int:
    if argv not in ([], ["--check"]):
        print("usage: python -m jattn.figures.measurements [--check]", file=sys.stderr)
        return 2
    if argv == ["--check"]:
        problems = check()
        for problem in problems:
            print(f"error: {problem}; run `make measurements`", file=sys.stderr)
        return 1 if problems else 0
    for path in write():
        print(f"wrote {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
