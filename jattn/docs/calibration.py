"""docs/measurements.md's section on the calibration and the README's ``calibration`` block
(docs/calibration.md), from ``runs/calibration/calibration.yaml`` (`make calibration`),
``runs/paper-seeds/`` (`make paper-seeds`: the fitted world rendered) and
``runs/calibration-worlds/`` (`make calibration-worlds`: Fig. 8's race in worlds not ruled out)."""

from __future__ import annotations

from typing import Any

from jattn.docs.cells import factor, minutes, over_seeds
from jattn.docs.sources import Sources

LABELS = {"evaluation.same_subject_accuracy": "same-subject", "evaluation.mixed_accuracy": "mixed",
          "headpose.delay_mean_s": "social delay, mean (s)", "headpose.delay_sd_s": "social delay, sd (s)",
          "evaluation.cross_subject_accuracy": "cross-subject",
          "evaluation.mixed_misclassified": "Fig. 7: mixed test samples misclassified (of 100)"}
PROTOCOLS = (("same_subject", "same-subject"), ("cross_subject", "cross-subject"), ("mixed", "mixed"))
FACTORS = (("rl", "reinforcement"), ("bandit", "contextual bandit"), ("passive", "passive"))


def _value(metric: str, value: Any) -> str:
    if value is None:
        return "n/a"
    if metric.endswith("accuracy"):
        return f"{100 * value:.1f}%"
    if metric.endswith("misclassified"):
        return f"{value:.1f}"
    return f"{value:.2f}"


def _pair(metric: str, values: list | None) -> str:
    if not values or None in values:
        return "none"
    return f"{_value(metric, values[0])}-{_value(metric, values[1])}"


def calibration_block(s: Sources) -> str:
    """The README's table: each of the paper's numbers beside the base world's and the fitted one's."""
    m = (s.calibration or {}).get("metrics")
    if not m:
        return "Not measured: `make calibration` measures it.\n"
    lines = ["| the paper's | role | paper [its sampling 95%] | default world, statistical (seeds 0-1) "
             "| fitted world, statistical "
             "(seeds 0-1) | fitted world, rendered (seeds 0-2: mean, range) | worlds not ruled out (5-95%) |",
             "|---|---|---|---|---|---|---|"]
    for metric, row in m["summaries"].items():
        sd = row["paper_sd"]
        paper = f"{_value(metric, row['paper'])} [{_value(metric, row['paper'] - 1.96 * sd)}, " \
                f"{_value(metric, row['paper'] + 1.96 * sd)}]"
        rendered = over_seeds(s, metric, "%" if metric.endswith("accuracy") else "", sweep="paper-seeds",
                              interval=False)
        lines.append(f"| {LABELS.get(metric, metric)} | {row['role']} | {paper} "
                     f"| {_value(metric, row['base_world'])} | {_value(metric, row['fitted_simulated'])} "
                     f"| {rendered} | {_pair(metric, row['not_ruled_out_range_5_95'])} |")
    lines += ["", f"Worlds not ruled out: {100 * m['not_ruled_out_fraction']:.1f}% of the plausible space "
              f"({m['design_points']} design points, {m['simulations']} simulations, "
              f"{minutes(m['cost']['design_wall_s'])} on 2 cores). The fitted world, design point "
              f"{m['fitted_point']}: "
              + ", ".join(f"{k} {v:.3g}" for k, v in m["fitted_values"].items()) + "."]
    return "\n".join(lines) + "\n"


def section(s: Sources) -> str:
    """docs/measurements.md's section."""
    m = (s.calibration or {}).get("metrics")
    lines = ["## Which world gives the paper's numbers (`make calibration`: docs/calibration.md)", ""]
    if not m:
        return "\n".join([*lines, "Not measured: `make calibration`, `make paper-seeds`, "
                                  "`make calibration-worlds`."])
    lines += [f"{m['method'][0].upper()}{m['method'][1:]}, cutoff {m['cutoff']:g}; waves of "
              f"{' + '.join(map(str, m['waves']))} design points besides the default world, each at seeds "
              f"{', '.join(map(str, m['seeds']))}, statistical perception. Default and fitted worlds' "
              "columns are their own runs' means (not the emulator's); the rendered column is "
              "`configs/paper.yaml` over seeds 0-2 (`runs/paper-seeds/`).", "", calibration_block(s),
              "| parameter | plausible range | default | fitted | not ruled out: extent, 5-95% |",
              "|---|---|---|---|---|"]
    for name, row in m["parameters"].items():
        extent = row.get("not_ruled_out")
        inner = row.get("not_ruled_out_5_95")
        where = ("ruled out everywhere" if not extent
                 else f"{extent[0]:.3g} to {extent[1]:.3g}, {inner[0]:.3g} to {inner[1]:.3g}")
        lines.append(f"| {name} | {row['range'][0]:g} to {row['range'][1]:g} | {row['default']:g} "
                     f"| {row['fitted']:.3g} | {where} |")
    cost = m["cost"]
    stages = ", ".join(f"{k} {minutes(v)}" for k, v in cost["stage_compute_s"].items())
    lines += ["", f"Cost: {minutes(cost['design_wall_s'])} of wall time on this machine (from the design's "
              f"first artifact to its last) for {cost['simulations']} "
              f"simulations, {cost['compute_s_per_simulation']:.0f} s of stage compute per simulation "
              f"(the stages' compute over the design, shared stages counted once: {stages}). "
              f"Failed runs: {len(m['failed_runs'])}."]
    scales = m.get("emulator_length_scales") or {}
    if scales:
        names = list(m["parameters"])
        lines += ["", "The emulators' length scales (in units of each range; at 20 a summary does not depend "
                  "on the parameter):", "", "| summary | " + " | ".join(names) + " |",
                  "|---|" + "---|" * len(names)]
        lines += [f"| {LABELS.get(k, k)} | " + " | ".join(f"{v:.2f}" for v in vs) + " |"
                  for k, vs in scales.items()]
    lines += ["", _check(s), "", _worlds(s, m)]
    return "\n".join(lines)


def _check(s: Sources) -> str:
    """The statistical mode against rendering at the fitted world, at the seeds both ran."""
    seeds = sorted(seed for mode, seed in s.fitted if mode == "statistical" and ("rendered", seed) in s.fitted)
    if not seeds:
        return "The statistical mode against rendering at the fitted world: not measured (`make paper-seeds`)."
    lines = ["The statistical mode against rendering at the fitted world, seed by seed (the design point's "
             "statistical runs; `configs/paper.yaml` rendered, with its 95% re-split interval):", "",
             "| seed | protocol | rendered [95%] | statistical | inside |", "|---|---|---|---|---|"]
    inside = total = 0
    for seed in seeds:
        rendered = (s.fitted[("rendered", seed)].get("evaluation") or {}).get("metrics") or {}
        statistical = (s.fitted[("statistical", seed)].get("evaluation") or {}).get("metrics") or {}
        for key, label in PROTOCOLS:
            value, low, high = (rendered.get(f"{key}_accuracy{end}") for end in ("", "_ci_low", "_ci_high"))
            theirs = statistical.get(f"{key}_accuracy")
            if None in (value, low, high, theirs):
                continue
            hit = low <= theirs <= high
            inside, total = inside + hit, total + 1
            lines.append(f"| {seed} | {label} | {100 * value:.1f}% [{100 * low:.1f}, {100 * high:.1f}] "
                         f"| {100 * theirs:.1f}% | {'yes' if hit else 'no'} |")
    lines += ["", f"{inside} of {total} statistical accuracies inside the rendered run's interval."]
    return "\n".join(lines)


def _worlds(s: Sources, m: dict[str, Any]) -> str:
    """Fig. 8's factors (same setting, 80%) in the base world and each world drawn from the region."""
    if not s.worlds:
        return "Fig. 8 across worlds not ruled out: not measured (`make calibration-worlds`)."
    drawn = m.get("drawn_worlds") or []
    lines = ["Fig. 8's factor (same setting, 80%, in her gaze events; ratio of Kaplan-Meier medians over "
             "the race's seeds 0-3, each world's five named people at every seed) in the default world and in "
             "worlds drawn at random from the region not ruled out:", "",
             "| world | parameters | " + " | ".join(label for _, label in FACTORS) + " |",
             "|---|---|" + "---|" * len(FACTORS)]
    for name, header in sorted(s.worlds.items(), key=lambda item: (item[0] != "base", item[0])):
        metrics = (header or {}).get("metrics") or {}
        index = int(name.split("-")[1]) if name.startswith("drawn-") else None
        values = drawn[index] if index is not None and index < len(drawn) else None
        described = "default" if values is None else ", ".join(f"{k} {v:.2f}" for k, v in values.items())
        cells = [factor(metrics.get(f"factor_events_80_{key}_same")) for key, _ in FACTORS]
        lines.append(f"| {name} | {described} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
