"""The page, ``docs/measurements.md``, section by section in its order: what the default run is
and where it was timed, the paper's numbers beside this run's, time, the arm, head pose and the
social delay, the run's report, the Gymnasium environments' speed, an off-the-shelf learner, and
the sources it was made from.
"""

from __future__ import annotations

import re

from jattn.docs import calibration, eyes
from jattn.docs.cells import minutes, num, pair, pct, run_seed
from jattn.docs.readme import results_block, targets_block
from jattn.docs.sources import BENCHMARKS, RUN, Sources, read_yaml, sources_section


def page(s: Sources) -> str:
    parts = [
        _intro(s),
        "## The paper's numbers beside this run's\n\n" + results_block(s),
        _time_section(s),
        _arm_section(s),
        _headpose_section(s),
        _report_section(s),
        eyes.section(s),
        calibration.section(s),
        _envs_section(s),
        _sb3_section(s),
        sources_section(s),
    ]
    return "\n\n".join(part.rstrip() for part in parts) + "\n"


def _intro(s: Sources) -> str:
    header = s.headers.get("evaluation") or {}
    git = header.get("git") or {}
    versions = header.get("versions") or {}
    made = (
        f"The default run (`runs/default/`, `configs/default.yaml`, seed {run_seed(s)}) was made at code "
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


def _time_section(s: Sources) -> str:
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
        lines.append(f"| `{name}` | {minutes((header or {}).get('compute_wall_s'))} |")
    lines += [
        "",
        "The README's targets, on a fresh clone (`benchmarks/bench_fresh_clone.py`; the first "
        "target includes creating the virtual environment and installing). Beside each, its time as a "
        "multiple of the reference workload's (`benchmarks/reference_workload.py`, measured just before "
        "and after the target, in the same session): machines of one kind differ by up to 2x, the "
        "multiple much less.",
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


def _arm_section(s: Sources) -> str:
    m = s.metric
    rows = [
        (
            "babbled hand located by stereo, error median / p95 / max",
            f"{num(m('babble', 'hand_error_mm_median'))} / {num(m('babble', 'hand_error_mm_p95'))} / "
            f"{num(m('babble', 'hand_error_mm_max'))} mm",
        ),
        ("babbling: kept samples located from a partly hidden mitten's rim", pct(m("babble", "partial_rate"))),
        (
            "babbling: poses no look found the hand in / redrawn for a collision",
            f"{pct(m('babble', 'lost_rate'))} / {pct(m('babble', 'collision_rate'))}",
        ),
        (
            "forward model chosen by 5-fold CV; its CV rms error",
            f"`{m('reach_model', 'model_family')}`, {num(m('reach_model', 'cv_rmse_mm'), 1)} mm",
        ),
        (
            "forward model on fresh poses (simulator), median / p95",
            pair(s, "reach_model", ("fk_error_mm_median", "fk_error_mm_p95"), 1, " mm"),
        ),
        (
            "Nico's held-out error where pointing ends (`edge_rmse_mm`); pointing support",
            f"{num(m('reach_model', 'edge_rmse_mm'), 1)} mm; {m('reach_model', 'pointing_support')}",
        ),
        (
            "analytic Jacobian against finite differences (relative)",
            "n/a"
            if m("reach_model", "jacobian_rel_error") is None
            else f"{m('reach_model', 'jacobian_rel_error'):.1e}",
        ),
        (
            "reaching, final error median / p95: visual feedback / model only",
            pair(s, "pointing", ("reach_error_mm_median", "reach_error_mm_p95"), 1, " mm; ")
            + f"{num(m('pointing', 'reach_error_mm_median_open_loop'), 1)} / "
            f"{num(m('pointing', 'reach_error_mm_p95_open_loop'), 1)} mm",
        ),
        (
            "PyBullet's IK on the true kinematics, same targets, median / p95",
            pair(s, "pointing", ("peer_ik_error_mm_median", "peer_ik_error_mm_p95"), 1, " mm"),
        ),
        (
            "pointing error, median / max: visual feedback / model only",
            pair(s, "pointing", ("pointing_error_deg_median", "pointing_error_deg_max"), 2, "°; ")
            + f"{num(m('pointing', 'pointing_error_deg_median_open_loop'))} / "
            f"{num(m('pointing', 'pointing_error_deg_max_open_loop'))}°",
        ),
        ("toys an observer reads from the arm", pct(m("pointing", "pointing_toy_accuracy"))),
        (
            "elbow cut: far targets / reachable targets",
            f"{pct(m('pointing', 'elbow_cut_rate_far'))} / {pct(m('pointing', 'elbow_cut_rate_reachable'))}",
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
        lines += [f"| {n} | {num(a, 1)} | {num(b, 1)} | {num(c, 1)} |" for n, a, b, c in curve]
    return "\n".join(lines)


def _headpose_section(s: Sources) -> str:
    m = s.metric
    rows = [
        (
            "head-pose error against the simulator, rms / median",
            pair(s, "headpose", ("headpose_error_deg_rms", "headpose_error_deg_median"), 2, "°"),
        ),
        (
            "the tracker's frame-to-frame jitter, her head not turning",
            f"{num(m('headpose', 'headpose_jitter_deg_rms'))}° rms",
        ),
        (
            "social delay estimated, mean / sd (simulated truth)",
            f"{num(m('headpose', 'delay_mean_s'))} / {num(m('headpose', 'delay_sd_s'))} s "
            f"({num(m('headpose', 'delay_mean_true_s'))} / {num(m('headpose', 'delay_sd_true_s'))})",
        ),
        (
            "delay per episode: median error / not estimated",
            f"{num(m('headpose', 'delay_error_s_median'))} s / {pct(m('headpose', 'delay_unestimated_rate'))}",
        ),
        (
            "her head turns: peak speed / duration, median",
            f"{num(m('headpose', 'head_peak_speed_deg_s_median'), 0)}°/s / "
            f"{num(m('headpose', 'head_turn_s_median'))} s",
        ),
        (
            "toy positions Nico recorded, error median / p95",
            f"{num(m('headpose', 'toy_position_error_mm_median'), 1)} / "
            f"{num(m('headpose', 'toy_position_error_mm_p95'), 1)} mm",
        ),
        ("label noise (she looked elsewhere than Nico pointed)", pct(m("headpose", "label_noise_rate"))),
        ("collection speed, rendered tracking (times real time)", num(m("headpose", "realtime_factor"), 1)),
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


def _report_section(s: Sources) -> str:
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


def _sb3_section(s: Sources) -> str:
    rows = []
    for path in s.paths:
        if path.parent == BENCHMARKS and path.name.startswith("sb3_"):
            record = read_yaml(s.root, path) or {}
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
        f"| {steps:,} | {seed} | {events:,} | {pct(a)} | {pct(b)} | {minutes(wall)} |"
        for steps, seed, events, a, b, wall in sorted(rows)
    ]
    return "\n".join(lines)


def _envs_section(s: Sources) -> str:
    record = read_yaml(s.root, BENCHMARKS / "envs.yaml") if BENCHMARKS / "envs.yaml" in s.paths else None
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
