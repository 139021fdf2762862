"""report.md's section on her eyes (docs/eyes.md): how well Nico read them, and every protocol by
what the network reads, beside the paper's and the Bayes references -- from the ``headpose`` and
``evaluation`` records of a run with ``eyes.read``."""

from __future__ import annotations

from jattn.figures.text import percent, percent_interval

PROTOCOLS = (("same_subject", "same-subject (80/20)"), ("cross_subject", "cross-subject"),
             ("mixed", "mixed (100/100)"), ("closed_loop", "closed loop, her own network"),
             ("moved_seat", "moved seat: her own network, she sits elsewhere"))


def section(headpose: dict, evaluation: dict, paper: dict) -> str | None:
    """The section, or None for a run that read only her head."""
    by_input = evaluation.get("by_input")
    if not by_input or "gaze_error_deg_rms" not in headpose:
        return None
    kinds = list(by_input)
    g = headpose
    lines = ["## Her eyes too: what the network reads", "",
             f"Nico read her gaze with its foveal cameras ({g['foveal_focal_px']:.0f} px focal length: her "
             f"iris ~{g['iris_diameter_px']:.1f} px across at {g['her_distance_m']:.2f} m, one pixel of iris "
             f"movement ~{g['deg_per_foveal_px']:.1f} deg of eye rotation) at "
             f"{percent(g['gaze_read_rate'])} of the samples whose head pose it tracked. Its error against "
             f"the simulator's gaze: {g['gaze_error_deg_rms']:.2f} deg rms, {g['gaze_error_deg_median']:.2f} "
             f"median (the head tracker's at the same samples: {g['head_error_deg_rms_at_samples']:.2f} deg "
             f"rms), in `{headpose['perception_mode']}` perception.", "",
             "| caregiver | gaze error, deg rms | read | her eyes in her head at the sample, median deg |",
             "|---|---|---|---|"]
    for name, error in g["gaze_error_deg_rms_by_subject"].items():
        lines.append(f"| {name} | {error:.2f} | {percent(g['gaze_read_rate_by_subject'].get(name))} | "
                     f"{g['eye_in_head_deg_median_by_subject'][name]:.1f} |")
    lines += ["", "Every protocol on the samples every input can read (so the head's here differ a little "
              "from the run without her eyes read); RBFN, 95% interval over re-splits (the closed loop's a "
              "Wilson interval), the Bayes reference in brackets.", "",
              "| protocol | paper (head) | " + " | ".join(kinds) + " |", "|---|---|" + "---|" * len(kinds)]
    for protocol, label in PROTOCOLS:
        cells = []
        for kind in kinds:
            entry = by_input[kind].get(protocol)
            if entry is None:
                cells.append("-")
                continue
            rbfn = entry["rbfn"]
            cell = percent_interval(rbfn["accuracy"], rbfn["ci_low"], rbfn["ci_high"])
            bayes = by_input[kind].get("bayes", {}).get(protocol)
            cells.append(cell + (f" ({percent(bayes)})" if bayes is not None else ""))
        reported = paper.get(f"{protocol}_accuracy")
        lines.append(f"| {label} | {percent(reported) if reported is not None else 'not reported'} | "
                     + " | ".join(cells) + " |")
    loops = {kind: by_input[kind]["closed_loop"] for kind in kinds[1:] if "closed_loop" in by_input[kind]}
    if loops:
        read = [f"{kind}: {percent(loop['read_rate'])} read, " + percent_interval(
            loop["read_trials"]["accuracy"], loop["read_trials"]["ci_low"], loop["read_trials"]["ci_high"])
                for kind, loop in loops.items()]
        lines += ["", "Closed loop: where Nico could not read her eyes when her head settled, her head network "
                  "answered; on the trials it read -- " + "; ".join(read) + "."]
    if "moved_seat_shift_m" in headpose:
        shifts = headpose["moved_seat_shift_m"].values()
        lines += ["", f"Moved seat: each caregiver sat {min(shifts) * 100:.0f}-{max(shifts) * 100:.0f} cm from "
                  "where she sat for her own set (`eyes.moved_seat_m`), sideways or back."]
    lines += ["", "`figures/inputs.png` draws the table and the mixed training samples for each input."]
    return "\n".join(lines)
