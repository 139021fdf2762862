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
         "rl": "reinforcement (after Triesch et al. 2006)",
         "bandit": "contextual bandit (LinUCB, Li et al. 2010)"}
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
    "bandit": ("the same as the reinforcement learner, frame for frame (the same sessions, grid and reward)",
               "disjoint LinUCB over the pose cells: per (cell, arm) its mean reward and an upper confidence "
               "bound; looks back at her after a toy"),
}


def _interval(record: dict, scale: float = 1.0, digits: int = 0) -> str:
    """This section's intervals: fixed ``digits``, thousands comma-grouped, 'n/a' for no mean."""
    return interval(record, scale=scale, digits=digits, thousands=True, missing="n/a")


def _number(value: float, digits: int = 0) -> str:
    return f"{value:,.{digits}f}"


def _reached(record: dict, unit: str, scale: float = 1.0) -> str:
    """Where the seeds' curves reach a level: the Kaplan-Meier median [95%], seeds reached."""
    count = f"({record['seeds_reached']}/{record['seeds']})"
    if record["median"] is None:
        return f"more than {_number(scale * record['budget'])} {unit} {count}"
    text = _number(scale * record["median"])
    if record["interval"]:
        high = "beyond the budget" if record["high"] is None else _number(scale * record["high"])
        low = "-" if record["low"] is None else _number(scale * record["low"])
        text += f" [{low}, {high}]"
    return f"{text} {count}"


def _factor(record: dict) -> str:
    if record["factor"] is None:
        reached = f"{record['seeds_reached_active']}/{record['seeds']}"
        return f"n/a (the active learner's median beyond its budget; {reached})"
    digits = 1 if record["factor"] < 100 else 0
    text = ("at least " if record["at_least"] else "") + _number(record["factor"], digits)
    if record["interval"]:
        text += (f" [at least {_number(record['low'], digits)}]" if record["one_sided"] else
                 f" [{_number(record['low'], digits)}, {_number(record['high'], digits)}]")
    return f"{text} ({record['seeds_reached_baseline']}/{record['seeds']} baseline, " \
           f"{record['seeds_reached_active']}/{record['seeds']} active)"


def section(learners: dict | None, tuning: dict | None, paper: dict) -> str:
    lines = ["## Fig. 8 measured: the active learner against the passive, the reinforcement and the bandit "
             "learner", ""]
    if learners is None:
        return "\n".join(lines + ["Not measured in this run: `make fig8` measures it."])
    m = learners["metrics"]
    levels = [round(100 * level) for level in m["levels"]]
    lines += [f"{m['seeds']} seeds (`learners.yaml`, `figures/fig8.png`), each with its own caregivers "
              f"(`learners.people: {learners['config']['learners']['people']}`): intervals are 95% over seeds, "
              "so over people. The same held-out caregiver-led trials for every learner and checkpoint; "
              f"chance {100 * m['chance']:.1f}%. Experience in her gaze events (a point is one) and in her "
              f"time (a point {m['point_s_mean']:.1f} s, a passive event {m['gaze_event_s_mean']:.1f} s, a "
              "reinforcement step 0.1 s, each measured). Where a curve reaches a level: per seed, on its "
              "monotone (isotonic) fit, log-linear between checkpoints; over the seeds, the Kaplan-Meier "
              "median and its 95% interval, a seed that never reached it counted as needing more than its "
              "budget (k/n reached). No interval from fewer than 3 seeds.", ""]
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
              "accuracy: the ratio of their Kaplan-Meier medians, 95% interval by bootstrap over seeds. "
              "\"At least\": the baseline's median is beyond its budget, which stands in; its interval is "
              "one-sided. In like units (her gaze events, her time) and in the paper's: the baseline's own "
              "samples or time steps over Nico's points plus its babbling samples "
              f"({m['babbling_samples']}), as the paper divides the literature's numbers by its 220 "
              "(sec. V, Table I: \"a factor of at least 50\"). The two differ because a reinforcement step is "
              "a tenth of a second, not a gaze event, and because babbling is not joint-attention experience.",
              "", "| setting | baseline | level | in her gaze events | in her time | in the paper's units |",
              "|---|---|---|---|---|---|"]
    baselines = [run.key for item, run in registry.runs() if run.baseline and item.name != registry.REFERENCE]
    for setting, _ in SETTINGS:
        for baseline in baselines:
            for level in levels:
                lines.append(f"| {setting} | {baseline} | {level}% | "
                             f"{_factor(m[f'factor_events_{level}_{baseline}_{setting}'])} | "
                             f"{_factor(m[f'factor_time_{level}_{baseline}_{setting}'])} | "
                             f"{_factor(m[f'factor_paper_{level}_{baseline}_{setting}'])} |")
    lines += ["", _control(m, levels), "", _receives(learners["config"], tuning), "", _tuning(learners, tuning)]
    return "\n".join(lines)


def _control(m: dict, levels: list[int]) -> str:
    rows = ["**Where the gain comes from** (`figures/fig8_control.png`, mixed): each learner on each kind of "
            "data, the first n samples, trained offline (the RBFN with its CV; the passive learner's network "
            "to convergence). Gaze-following labels differ from Nico's points only in who chose the toy: "
            "beside each point, the same caregiver, timeline, tracker and 2 s extraction on the same layout, "
            "as many, but she looks at a toy of her own choosing, labelled where Nico's survey put it.", "",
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
        counted = item.checkpoints_of or tuned
        budget = (f"{settings[f'{counted}_checkpoints'][-1]:,} {unit} mixed, "
                  f"{settings[f'{counted}_same_checkpoints'][-1]:,} per caregiver same")
        if tuning is None or f"trials_{tuned}" not in tuning["metrics"]:
            candidates, objective = "not tuned in this run", "-"
        else:
            t = tuning["metrics"]
            candidates = (f"{t[f'trials_{tuned}']} ({len(t[f'tuned_{tuned}'])} constants: "
                          f"{', '.join(t[f'tuned_{tuned}'])})")
            objective = f"{t['objective']}, seeds {t['seeds']}"
        inputs, updates = RECEIVES.get(name, ("-", "-"))
        rows.append(f"| {name} | {inputs} | {updates} | {budget} | {candidates} | {objective} |")
    return "\n".join(rows)


def _tuning(learners: dict, tuning: dict | None) -> str:
    used = learners["metrics"].get("tuning", {})
    if used.get("digest"):
        world = ("it was tuned on this world." if used["world_matches"] else
                 "**it was tuned on another world** (its digest differs).")
        source = (f"The comparison ran with the winners of the tuning `{used['digest'][:12]}` "
                  f"(`data/learners_tuned.yaml`); {world}")
    else:
        source = "The comparison ran with the modules' defaults: no tuning's winners in its config."
    if tuning is None:
        return f"**Tuning.** {source} No `learners_tuning.yaml` in this run (`make tune-learners`)."
    t = tuning["metrics"]
    rows = [f"**Tuning** (`jattn tune-learners`: every learner the module's defaults, then {t['rounds']} "
            f"rounds of {t['candidates_per_round']} Sobol candidates, each later round around the best so far; "
            f"on seeds {t['seeds']}, their own people, none reported above; both settings; objective: "
            f"{t['objective']}). "
            f"{source} A winner within {100 * t['edge']:.0f}% of an end of the ground searched is flagged, "
            "unless that end is a limit, physical or a stated compute cap (its reason given).", "",
            "| learner | constant | searched | winner | at an end |", "|---|---|---|---|---|"]
    tuned = [item.name for item in registry.LEARNERS if f"best_{item.name}" in t]
    for key in tuned:
        best, edges = t[f"best_{key}"], t[f"best_on_edge_{key}"]
        for constant, bound in t[f"tuned_{key}"].items():
            low, high = bound["searched"]
            edge = {"flagged": "**flagged**"}.get(edges.get(constant, ""), edges.get(constant) or "no")
            rows.append(f"| {key} | {constant} | {low:g}-{high:g} ({bound['scale']}) | "
                        f"{best.get(constant, 'module default')} | {edge} |")
    scores = "; ".join(f"{key} {100 * t[f'score_default_{key}']:.1f}% -> {100 * t[f'score_best_{key}']:.1f}% "
                       f"(candidate {t[f'best_candidate_{key}']} of {t[f'trials_{key}']})" for key in tuned)
    return "\n".join(rows + ["", f"Objective, module defaults -> winner: {scores}."])
