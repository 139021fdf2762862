"""The report's section on Nico choosing its samples (``jattn active``), read from
``runs/<run>/active.yaml``; nothing here computes a result."""

from __future__ import annotations

from jattn.figures.text import interval, percent

SETTINGS = (("same", "Same-subject"), ("mixed", "Mixed"))


def _level(level: float) -> str:
    return f"{100 * level:g}"  # as stages/active.level_key names it


def _reached(summary: dict) -> str:
    """Points (or minutes) to a level over the seeds that reached it, and how many did."""
    if summary["mean"] is None:
        return f"not within {summary['budget']:.0f} (0/{summary['seeds']})"
    return f"{interval(summary)}, {summary['seeds_reached']}/{summary['seeds']}"


def _factor(summary: dict) -> str:
    if summary["mean"] is None:
        return f"n/a (0/{summary['seeds']})"
    bound = "more than " if summary["more_than"] else ""
    return (f"{bound}{interval(summary, digits=2, unit='×')}, "
            f"{summary['active_seeds_reached']}/{summary['seeds']}")


def _level_table(m: dict, setting: str, title: str, policies: list[str]) -> list[str]:
    levels = m[f"levels_{setting}"]
    columns = [f"points to {_level(v)}% | minutes to {_level(v)}% | factor vs uniform, {_level(v)}%"
               for v in levels]
    header = "| policy | " + " | ".join(columns) + " |"
    lines = [f"{title}, at levels {', '.join(_level(v) + '%' for v in levels)}:", "", header,
             "|---|" + "---|---|---|" * len(levels)]
    for p in policies:
        cells = []
        for level in levels:
            name = f"{_level(level)}_{setting}_{p}"
            factor = "— (the reference)" if p == "uniform" else _factor(m[f"factor_{name}"])
            minutes = interval(m[f"minutes_to_{name}"], unit=" min", missing="—")
            cells += [_reached(m[f"points_to_{name}"]), minutes, factor]
        lines.append(f"| {p} | " + " | ".join(cells) + " |")
    return lines + [""]


def section(record: dict | None) -> str:
    lines = ["## Beyond the paper: Nico chooses which toy to point at, and when to stop", ""]
    if record is None:
        return "\n".join(lines + ["Not measured in this run: `make active` measures it."])
    m = record["metrics"]
    if "levels_same" not in m:
        return "\n".join(lines + ["`active.yaml` is from an older `jattn active`: `make active` measures "
                                  "it anew."])
    budget = m["budget"]
    policies = [key[len("same_at_budget_"):] for key in m if key.startswith("same_at_budget_")]
    lines += [f"`jattn active`, {m['seeds']} seeds, statistical perception, the paper's RBFN trained on "
              "each policy's samples and scored on held-out caregiver-led trials (`active.yaml`, "
              f"`figures/active_curve.png`). Uniform (the paper's protocol) after {budget} points per "
              f"caregiver: same-subject {percent(m['uniform_same_at_budget'])}, "
              f"mixed {percent(m['uniform_mixed_at_budget'])}.", "",
              "The policies are compared where each seed's curve first reaches a level below uniform's plateau "
              "(log-linear between checkpoints): points per caregiver and minutes with each caregiver "
              f"(one point {m['point_s_mean']:.1f} s, its whole episode), geometric mean [95% t-interval over "
              "the seeds that reached it], seeds reached; the factor is uniform's points / the policy's per "
              "seed (above 1: the policy needs fewer), \"more than\" where uniform did not reach the level "
              f"within {budget} on a seed and its budget stands in.", ""]
    for setting, title in SETTINGS:
        lines += _level_table(m, setting, title, policies)
    lines += [f"| policy | same-subject at {budget} | mixed at {budget} | `estimate` stops at (median) | "
              "its estimate there | the truth there | stop reasons (target / no gain / budget) | "
              "thinking per point, median / max |",
              "|---|---|---|---|---|---|---|---|"]
    for p in policies:
        reasons = m[f"stop_reasons_{p}"]
        lines.append(
            f"| {p} | {percent(m[f'same_at_budget_{p}'])} | {percent(m[f'mixed_at_budget_{p}'])} | "
            f"{m[f'stop_samples_median_{p}']:.0f} | {percent(m[f'stop_estimated_accuracy_median_{p}'])} | "
            f"{percent(m[f'stop_true_accuracy_median_{p}'])} | "
            f"{reasons['target']} / {reasons['no gain']} / {reasons['budget']} | "
            f"{m[f'think_ms_median_{p}']:.0f} / {m[f'think_ms_max_{p}']:.0f} ms |")
    lines += ["", "Nico's estimate is the held-out agreement of its network with its own labels: what it can "
              "know without the test. The truth is the same network scored on her held-out trials. The "
              "thinking "
              "column is the time between one point's sample and the choice of the next toy; the next point "
              "waits for it, a 10 Hz frame lasts 100 ms."]
    return "\n".join(lines)
