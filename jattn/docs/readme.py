"""The README's generated blocks (the set-up commands' times, the results, the make targets),
rewritten between their markers from the same sources as ``docs/measurements.md``."""

from __future__ import annotations

import re

from jattn.docs.calibration import calibration_block
from jattn.docs.cells import ci, factor, minutes, num, over_seeds, pct, run_seed, sweep_seeds
from jattn.docs.eyes import eyes_block
from jattn.docs.sources import Sources
from jattn.figures.report import load_paper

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
        "the same search for every learner (`learners_tuning.*`, `data/learners_tuned.yaml`)",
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
    ("eyes", "her eyes drawn and read: every protocol for each network input, the moved seat (`runs/eyes/`)",
     False, ("eyes", "evaluation")),
    ("eyes-seeds", "`make eyes` over seeds 0-2 (`runs/eyes-seeds/`)", False, ("sweep", "eyes-seeds")),
    ("calibration", "which world gives the paper's numbers: history matching (`runs/calibration/`)", False,
     ("calibration", "calibration")),
    ("calibration-worlds",
     "Fig. 8's race in worlds the calibration does not rule out (`runs/calibration-worlds/`)",
     False, ("sweep", "calibration-worlds")),
    ("paper-seeds", "the fitted world, `configs/paper.yaml`, rendered over seeds 0-2 (`runs/paper-seeds/`)",
     False, ("sweep", "paper-seeds")),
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


def results_block(s: Sources) -> str:
    """The README's short table: the paper's numbers beside the default run's and the spread."""
    paper = load_paper()
    rows = [
        (
            "same-subject recognition (80/20)",
            pct(paper["same_subject_accuracy"]),
            ci(s, "evaluation", "same_subject_accuracy"),
            over_seeds(s, "evaluation.same_subject_accuracy"),
        ),
        (
            "cross-subject recognition",
            pct(paper["cross_subject_accuracy"]),
            ci(s, "evaluation", "cross_subject_accuracy"),
            over_seeds(s, "evaluation.cross_subject_accuracy"),
        ),
        (
            "mixed, five people (100/100)",
            pct(paper["mixed_accuracy"]),
            ci(s, "evaluation", "mixed_accuracy"),
            over_seeds(s, "evaluation.mixed_accuracy"),
        ),
        (
            "closed loop, her own network",
            "not reported",
            ci(s, "evaluation", "closed_loop_success_rate", "closed_loop_success"),
            over_seeds(s, "evaluation.closed_loop_success_rate"),
        ),
        (
            "social delay, mean / sd (s)",
            f"{paper['social_delay_mean_s']:.2f} / {paper['social_delay_sd_s']:.2f}",
            f"{num(s.metric('headpose', 'delay_mean_s'))} / {num(s.metric('headpose', 'delay_sd_s'))}",
            f"{over_seeds(s, 'headpose.delay_mean_s', 's')} / {over_seeds(s, 'headpose.delay_sd_s', 's')}",
        ),
        (
            "pointing error, median",
            "not reported",
            num(s.metric("pointing", "pointing_error_deg_median"), 2, "°"),
            over_seeds(s, "pointing.pointing_error_deg_median", "°"),
        ),
    ]
    lines = [
        f"| | paper | this run (seed {run_seed(s)}) [95%] | {sweep_seeds(s)}: mean [95%], range |",
        "|---|---|---|---|",
    ]
    lines += [f"| {' | '.join(row)} |" for row in rows]
    return "\n".join(lines) + "\n\n" + fig8_block(s)


# Fig. 8's headline: each baseline's experience over the active learner's, at the level the
# active learner's median reaches in each setting (same: 80%, mixed: 70%).
FIG8_LEVELS = (("same", 80), ("mixed", 70))
FIG8_BASELINES = (("passive", "passive (Nagai et al.)"), ("rl", "reinforcement (Triesch et al.)"),
                  ("bandit", "contextual bandit (LinUCB)"))


def fig8_block(s: Sources) -> str:
    """Fig. 8's factors, in her gaze events and in the paper's units, over the race's own seeds."""
    seeds = s.metric("learners", "seeds")
    lines = [f"Fig. 8: how many times the active learner's experience each baseline needs for the same "
             f"accuracy (ratio of Kaplan-Meier medians over the race's {seeds or '?'} seeds, each its own "
             "people; 95% bootstrap interval; \"at least\" where the baseline's median is beyond its "
             "budget). The paper: \"a factor of at least 50\", in its units (the literature's samples or "
             "time steps over its 220, babbling included); like units count her gaze events for every "
             "learner (`docs/learners.md`, *Units*).", "",
             "| baseline, setting, level | paper | in her gaze events | in the paper's units |",
             "|---|---|---|---|"]
    for setting, level in FIG8_LEVELS:
        for key, name in FIG8_BASELINES:
            lines.append(f"| {name}, {setting}, {level}% | at least 50 | "
                         f"{factor(s.metric('learners', f'factor_events_{level}_{key}_{setting}'))} | "
                         f"{factor(s.metric('learners', f'factor_paper_{level}_{key}_{setting}'))} |")
    return "\n".join(lines) + "\n"


def commands_block(s: Sources) -> str:
    """The README's two set-up commands with their times."""

    def took(target: str) -> str:
        entry = ((s.clone or {}).get("targets") or {}).get(target) or {}
        if entry.get("exit_code") != 0:
            return "not timed yet"
        cores = ((s.clone or {}).get("machine") or {}).get("cores")
        return (
            minutes(entry["wall_s"])
            + (f" on {cores} cores" if cores else "")
            + (", install included" if entry.get("installs") else "")
        )

    return (
        "```bash\n"
        f"make all    # {took('all')}: creates .venv, runs the paper's experiment -> runs/default/\n"
        f"make test   # {took('test')}: pytest, ruff and the import contracts\n```\n"
    )


def targets_block(s: Sources) -> str:
    """The README's table of make targets, with the time each took where one was measured."""
    lines = ["| target | makes | time | in `make all` |", "|---|---|---|---|"]
    for target, makes, in_all, timing in TARGETS:
        lines.append(f"| `make {target}` | {makes} | {_time(s, timing)} | {'yes' if in_all else 'no'} |")
    return "\n".join(lines) + "\n"


def _time(s: Sources, timing: tuple[str, str] | None) -> str:
    if timing is None:
        return "-"
    kind, name = timing
    if kind == "clone":  # a fresh clone's `make <target>`, the first one installing
        entry = ((s.clone or {}).get("targets") or {}).get(name)
        if not entry or entry.get("exit_code") != 0:
            return "not measured"
        ratio = entry.get("in_references")  # the target in units of benchmarks/reference_workload.py
        return (minutes(entry["wall_s"]) + (", install included" if entry.get("installs") else "")
                + (f"; {ratio:.0f}x the reference workload" if ratio is not None else ""))
    if kind == "eyes":  # the eyes run's collection and evaluation: what `make eyes` adds to `make all`'s
        times = [(s.eyes.get(name) or {}).get("compute_wall_s") for name in ("headpose", "evaluation")]
        return "not measured" if None in times else f"{minutes(sum(times))} (its collection and evaluation)"
    if kind == "calibration":  # the whole calibration's wall time
        wall_s = (((s.calibration or {}).get("metrics") or {}).get("cost") or {}).get("wall_s")
        return "not measured" if wall_s is None else f"{minutes(wall_s)} (the calibration)"
    if kind == "stage":  # the stage's own compute, within `make all`
        wall_s = (s.headers.get(name) or {}).get("compute_wall_s")
        return "not measured" if wall_s is None else f"{minutes(wall_s)} (its stage)"
    wall_s = (s.sweeps.get(name) or {}).get("wall_s")  # the sweep's whole wall time
    return "not measured" if wall_s is None else f"{minutes(wall_s)} (the sweep)"


def rewrite(text: str, s: Sources) -> str:
    """``text`` (the README) with each generated block between its markers made anew; a block this
    does not write is left as it is."""
    blocks = {
        "commands": commands_block(s),
        "results": results_block(s),
        "targets": targets_block(s),
        "eyes": eyes_block(s),
        "calibration": calibration_block(s),
    }
    return BLOCK.sub(
        lambda match: match.group(1) + blocks.get(match.group(2), match.group(3)) + match.group(4), text
    )
