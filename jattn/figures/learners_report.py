"""The report's section on Fig. 8 measured: ``compare-learners`` (and ``tune-learners``) as read
from ``runs/<run>/learners.yaml`` and ``learners_tuning.yaml``; nothing here computes a result."""

from __future__ import annotations

from jattn.figures.text import interval
from jattn.race import registry
from jattn.race.learner import EVENTS, FRAMES, POINTS

# Each raced curve's name in the tables, by its key in the learners artifact (a learner added to
# the race's registry without one is named by its key).
NAMES = {"active": "active: Nico points (the paper)",
         "passive": "passive, toys placed anew (after Nagai et al. 2003)",
         "passive_fixed": "passive, toys where they are",
         "rl": "reinforcement (after Triesch et al. 2006)"}
UNITS = {POINTS: "points", EVENTS: "events", FRAMES: "steps"}  # what a learner's checkpoints count
SETTINGS = (("same", "Same-subject (one learner per caregiver, her experience alone; the paper's Fig. 8)"),
            ("mixed", "Mixed (one learner of all caregivers, in turn)"))
CONTROLS = (("rbfn_pointing", "the paper's RBFN", "Nico's points"),
            ("network_pointing", "the passive learner's network", "Nico's points"),
            ("rbfn_gazefollowing", "the paper's RBFN", "gaze-following labels"),
            ("network_gazefollowing", "the passive learner's network", "gaze-following labels"))
# What each learner receives: the side-by-side table (inputs and updates; budgets and tuning
# come from the artifacts).
RECEIVES = {
    "active": ("her head pose as tracked 2 s after the arm stops; the pointed toy where Nico's stereo saw it",
               "the paper's RBFN refit at every checkpoint, (spread, goal) by 5-fold CV on its own samples"),
    "passive": ("her tracked resting head pose; her face where Nico found it; the toys where Nico's stereo "
                "puts them (placed anew: the survey's error)",
                "blocks of events, then minibatch back-propagation replaying its latest successes, a "
                "decaying rate"),
    "rl": ("her tracked head pose every 10 Hz frame while Nico looks at her, what is at its fovea (through "
           "the reward); its grid spans the directions from her face to the toys as Nico perceived them",
           "SARSA with softmax, a step decaying with each pair's visits"),
}


def _interval(record: dict, scale: float = 1.0, digits: int = 0) -> str:
    """This section's intervals: fixed ``digits``, thousands comma-grouped, 'n/a' for no mean."""
    return interval(record, scale=scale, digits=digits, thousands=True, missing="n/a")


def _reached(record: dict, unit: str, scale: float = 1.0) -> str:
    """Where the seeds' curves reach a level: geometric mean [95%] over those that did."""
    if not record["seeds_reached"]:
        return f"not within {scale * record['budget']:,.0f} {unit} (0/{record['seeds']})"
    return f"{_interval(record, scale)} ({record['seeds_reached']}/{record['seeds']})"


def _factor(record: dict) -> str:
    if record["mean"] is None:
        return f"n/a (the active learner reached it on 0/{record['seeds']})"
    more = "more than " if record["more_than"] else ""
    digits = 1 if record["mean"] < 100 else 0
    return (f"{more}{_interval(record, digits=digits)} ({record['seeds_reached']}/{record['seeds']} both, "
            f"{record['active_seeds_reached']} active)")


def section(learners: dict | None, tuning: dict | None, paper: dict) -> str:
    lines = ["## Fig. 8 measured: the active, the passive and the reinforcement learner", ""]
    if learners is None:
        return "\n".join(lines + ["Not measured in this run: `make fig8` measures it."])
    m = learners["metrics"]
    levels = [round(100 * level) for level in m["levels"]]
    lines += [f"{m['seeds']} seeds (`learners.yaml`, `figures/fig8.png`), each with its own caregivers "
              f"(`learners.people: {learners['config']['learners']['people']}`): intervals are 95% over seeds, "
              "so over people. The same held-out caregiver-led trials for every learner and checkpoint; "
              f"chance {100 * m['chance']:.1f}%. Experience in her gaze events (a point is one) and in her "
              f"time (a point {m['point_s_mean']:.1f} s, a passive event {m['gaze_event_s_mean']:.1f} s, a "
              "reinforcement step 0.1 s, each measured). Where a curve reaches a level: per seed, log-linear "
              "between checkpoints; geometric mean and 95% interval over the seeds that reached it (k/n).", ""]
    for setting, title in SETTINGS:
        lines += [f"**{title}.**", "",
                  "| learner | accuracy at its budget | "
                  + " | ".join(f"events to {level}%" for level in levels) + " | area under the curve |",
                  "|---|---|" + "---|" * len(levels) + "---|"]
        for item, run in registry.runs():
            key = f"{run.key}_{setting}"
            if f"budget_{key}" not in m:
                continue
            unit = "points" if item.unit == POINTS else "events"  # events_to: her gaze events
            lines.append(f"| {NAMES.get(run.key, run.key)} | {_interval(m[f'final_accuracy_{key}'], 100, 1)}% "
                         f"after {m[f'budget_{key}']:,} {UNITS[item.unit]} | "
                         + " | ".join(_reached(m[f"events_to_{level}_{key}"], unit) for level in levels)
                         + f" | {100 * m[f'auc_{key}']:.1f}% |")
        lines.append("")
    lines += ["**The factor**: how many times the active learner's experience a baseline needs for the same "
              "accuracy, per seed (geometric mean [95%], seeds where both reached it / where the active did). "
              "\"More than\": a baseline did not reach it on some seed, and its budget stands in. "
              "The paper says \"a factor of at least 50\" (sec. V, from the literature's numbers).", "",
              "| setting | baseline | level | in her gaze events | in her time |", "|---|---|---|---|---|"]
    baselines = [run.key for item, run in registry.runs() if run.baseline and item.name != registry.REFERENCE]
    for setting, _ in SETTINGS:
        for baseline in baselines:
            for level in levels:
                lines.append(f"| {setting} | {baseline} | {level}% | "
                             f"{_factor(m[f'factor_events_{level}_{baseline}_{setting}'])} | "
                             f"{_factor(m[f'factor_time_{level}_{baseline}_{setting}'])} |")
    lines += ["", _control(m, levels), "", _receives(learners["config"], tuning), "", _tuning(learners, tuning)]
    return "\n".join(lines)


def _control(m: dict, levels: list[int]) -> str:
    rows = ["**Where the gain comes from** (`figures/fig8_control.png`, mixed): each learner on each kind of "
            "data, the first n samples, trained offline (the RBFN with its CV; the passive learner's network "
            "to convergence). Gaze-following labels are the (her pose, the toy at Nico's fovea) pairs the "
            "passive learner learns from, toys placed anew: early on, the toy its visual attention picked.", "",
            f"| learner | data | accuracy at {m['budget_active_mixed']} samples | "
            + " | ".join(f"samples to {level}%" for level in levels) + " |",
            "|---|---|---|" + "---|" * len(levels)]
    for name, learner, data in CONTROLS:
        rows.append(f"| {learner} | {data} | {_interval(m[f'control_final_accuracy_{name}'], 100, 1)}% | "
                    + " | ".join(_reached(m[f"control_samples_to_{level}_{name}"], "samples")
                                 for level in levels) + " |")
    return "\n".join(rows)


def _receives(config: dict, tuning: dict | None) -> str:
    settings = config["learners"]
    rows = ["**What each learner receives.**", "",
            "| learner | inputs (all from Nico's perception) | updates | budget | tuning candidates | "
            "tuning objective |", "|---|---|---|---|---|---|"]
    for item in registry.LEARNERS:
        name, tuned, unit = item.artifact_key, item.name, UNITS[item.unit]
        budget = (f"{settings[f'{tuned}_checkpoints'][-1]:,} {unit} mixed, "
                  f"{settings[f'{tuned}_same_checkpoints'][-1]:,} per caregiver same")
        if tuning is None or f"candidates_{tuned}" not in tuning["metrics"]:
            candidates, objective = "not tuned in this run", "-"
        else:
            t = tuning["metrics"]
            candidates = (f"{len(t[f'candidates_{tuned}'])} ({len(t[f'tuned_{tuned}'])} dimensions: "
                          f"{', '.join(t[f'tuned_{tuned}'])})")
            objective = f"{t['objective']}, seeds {t['seeds']}"
        inputs, updates = RECEIVES.get(name, ("-", "-"))
        rows.append(f"| {name} | {inputs} | {updates} | {budget} | {candidates} | {objective} |")
    return "\n".join(rows)


def _tuning(learners: dict, tuning: dict | None) -> str:
    if tuning is None:
        return ("**Tuning.** No `learners_tuning.yaml` in this run: the learners ran with the parameters of "
                "the config (`jattn tune-learners` gives every learner the same search).")
    t = tuning["metrics"]
    used = learners["config"]["learners"]
    rows = [f"**Tuning** (`jattn tune-learners`, a Sobol design of {t['candidates_per_dimension']} or more "
            f"candidates per dimension after the module's defaults, on seeds {t['seeds']}: their own people, "
            f"none reported above; {t['setting']} setting; objective: {t['objective']}). A winner within "
            f"{100 * t['edge']:.0f}% of its range's end is flagged.", "",
            "| learner | parameter | range | winner | on the edge |", "|---|---|---|---|---|"]
    tuned = [item.name for item in registry.LEARNERS if f"best_{item.name}" in t]
    for key in tuned:
        best = t[f"best_{key}"]
        for parameter, (scale, low, high) in t[f"tuned_{key}"].items():
            winner = best.get(parameter, "module default")
            edge = "**yes**" if parameter in t[f"best_on_edge_{key}"] else "no"
            rows.append(f"| {key} | {parameter} | {low:g}-{high:g} ({scale}) | {winner} | {edge} |")
    scores = "; ".join(f"{key} {100 * t[f'score_default_{key}']:.1f}% -> "
                       f"{100 * t[f'score_best_{key}']:.1f}% (candidate {t[f'best_candidate_{key}']})"
                       for key in tuned)
    same = all(used[key] == t[f"best_{key}"] for key in tuned)
    verdict = ("The comparison ran with the search's winners." if same else
               "**The comparison's parameters differ from the search's winners** (`learners.*` in the config).")
    return "\n".join(rows + ["", f"Objective, module defaults -> winner: {scores}. {verdict}"])
