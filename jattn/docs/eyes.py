"""docs/measurements.md's section on her eyes and the README's ``eyes`` block (docs/eyes.md), from
``runs/eyes/`` (`make eyes`), ``runs/eyes-seeds/`` (`make eyes-seeds`) and
``benchmarks/results/eyes.yaml`` (``benchmarks/bench_eyes.py``)."""

from __future__ import annotations

from typing import Any

from jattn.artifacts.headpose import INPUTS as ALL_INPUTS
from jattn.artifacts.headpose import input_slug
from jattn.docs.cells import num, over_seeds, pct
from jattn.docs.sources import BENCHMARKS, Sources, read_yaml
from jattn.figures.report import load_paper

INPUTS = tuple((kind, input_slug(kind)) for kind in ALL_INPUTS)
PROTOCOLS = (("same_subject", "same-subject (80/20)"), ("cross_subject", "cross-subject"),
             ("mixed", "mixed (100/100)"), ("closed_loop", "closed loop, her own network"),
             ("moved_seat", "moved seat: she sits 10-30 cm elsewhere"))
BENCH = BENCHMARKS / "eyes.yaml"
SWEEP = "eyes-seeds"


def _metrics(s: Sources, artifact: str) -> dict:
    return ((s.eyes.get(artifact) or {}).get("metrics")) or {}


def _cell(entry: dict | None) -> str:
    if not entry or "rbfn" not in entry:
        return "-"
    rbfn = entry["rbfn"]
    return f"{pct(rbfn['accuracy'])} [{100 * rbfn['ci_low']:.1f}, {100 * rbfn['ci_high']:.1f}]"


def eyes_block(s: Sources) -> str:
    """The table: each protocol by input, the eyes run (seed 7) and the spread over seeds 0-2."""
    by_input = _metrics(s, "evaluation").get("by_input")
    if not by_input:
        return "Not measured: `make eyes` and `make eyes-seeds` measure it.\n"
    paper = load_paper()
    seed = ((s.eyes.get("evaluation") or {}).get("config") or {}).get("run", {}).get("seed")
    lines = [f"| protocol | paper (head) | input | this run (seed {seed}) [95%] | seeds 0-2: mean, range |",
             "|---|---|---|---|---|"]
    for protocol, label in PROTOCOLS:
        reported = paper.get(f"{protocol}_accuracy")
        first = (label, pct(reported) if reported else "not reported")
        for k, (kind, slug) in enumerate(INPUTS):
            name, theirs = first if k == 0 else ("", "")
            spread = over_seeds(s, f"evaluation.{protocol}_accuracy__{slug}", sweep=SWEEP, interval=False)
            here = _cell(by_input.get(kind, {}).get(protocol))
            lines.append(f"| {name} | {theirs} | {kind} | {here} | {spread} |")
    h = _metrics(s, "headpose")
    lines += ["", f"Her gaze as Nico's foveal cameras read it: {num(h.get('gaze_error_deg_rms'))}° rms "
              f"({num(h.get('gaze_error_deg_median'))}° median) against the simulator's at seed {seed}, "
              f"{over_seeds(s, 'headpose.gaze_error_deg_rms', '°', sweep=SWEEP)} over seeds 0-2; read at "
              f"{pct(h.get('gaze_read_rate'))} of the samples (the head tracker: "
              f"{num(h.get('head_error_deg_rms_at_samples'))}° rms at the same samples)."]
    return "\n".join(lines) + "\n"


def section(s: Sources) -> str:
    """docs/measurements.md's section."""
    h, e = _metrics(s, "headpose"), _metrics(s, "evaluation")
    lines = ["## Her eyes too (`make eyes`, `make eyes-seeds`: docs/eyes.md)", "",
             "Every protocol for each network input, on the samples all three can read: RBFN, 95% interval "
             "over re-splits (the closed loop's a Wilson interval); over seeds 0-2 the mean and range (a "
             "t-interval of three seeds would leave [0, 1]), the gaze error's with its t-interval.", "",
             eyes_block(s)]
    if h:
        lines += ["| caregiver | gaze error, ° rms | read | her eyes in her head at the sample, median ° |",
                  "|---|---|---|---|"]
        read = h.get("gaze_read_rate_by_subject") or {}
        turned = h.get("eye_in_head_deg_median_by_subject") or {}
        for name, error in (h.get("gaze_error_deg_rms_by_subject") or {}).items():
            lines.append(f"| {name} | {num(error)} | {pct(read.get(name))} | {num(turned.get(name), 1)} |")
        lines += ["", f"The pixel geometry: her iris spans {num(h.get('iris_diameter_px'), 1)} foveal px at "
                  f"{num(h.get('her_distance_m'))} m, and one pixel of iris movement is "
                  f"{num(h.get('deg_per_foveal_px'), 1)}° of eye rotation."]
        bayes = {kind: (e.get("by_input") or {}).get(kind, {}).get("bayes", {}) for kind, _ in INPUTS}
        cells = [f"{kind} " + " / ".join(pct(b.get(p)) for p in ("same_subject", "cross_subject", "mixed"))
                 for kind, b in bayes.items() if b]
        lines += ["", "Bayes references (her true head pose or gaze, the reading's frame-to-frame jitter), "
                  "same / cross / mixed: " + "; ".join(cells) + "."]
    bench = read_yaml(s.root, BENCH) if BENCH in s.paths else None
    if bench:
        lines += ["", _bench(bench)]
    return "\n".join(lines)


def _bench(bench: dict[str, Any]) -> str:
    """``benchmarks/bench_eyes.py``'s findings: her eyes drawn, statistical against rendered, cost."""
    seeds = {name: row for name, row in bench.items() if name.startswith("seed-")}
    lines = ["`benchmarks/bench_eyes.py`:", "",
             "| seed | head samples moved by her eyes drawn, median / p95 | head error rms without / with eyes "
             "| gaze error rms rendered / statistical | collect-headpose compute, head only / eyes "
             "| evaluate compute, head only / eyes |", "|---|---|---|---|---|---|"]

    def two(a: float, b: float, unit: str = "°") -> str:
        return f"{a:.2f}{unit} / {b:.2f}{unit}"

    def took(stage: dict) -> str:
        return f"{stage['head_only_s'] / 60:.1f} / {stage['eyes_s'] / 60:.1f} min"

    for name, row in seeds.items():
        drawn, cost = row["eyes_drawn"], row["cost"]
        gaze = (row.get("statistical") or {}).get("gaze_error_deg_rms")
        lines.append(f"| {name[5:]} | {two(drawn['sample_moved_deg_median'], drawn['sample_moved_deg_p95'])} | "
                     f"{two(drawn['error_deg_rms_without_eyes'], drawn['error_deg_rms_with_eyes'])} | "
                     f"{two(gaze['rendered'], gaze['statistical']) if gaze else 'not run'} | "
                     f"{took(cost['headpose'])} | {took(cost['evaluation'])} |")
    inside = bench.get("inside") or {}
    lines += ["", f"The statistical mode's gaze model against rendering: {inside.get('count')} of "
              f"{inside.get('of')} (seed, input, protocol) accuracies inside the rendered run's 95% re-split "
              "interval (the one outside: head+eyes cross-subject). The eyes run collects 150 points per "
              "caregiver and 20 at her moved seat (the head-only run 100), and seeds 0-2's ran each stage in "
              "one process (a sweep's points), so its compute is not the eye reading's alone."]
    return "\n".join(lines)
