"""Her eyes too (docs/eyes.md), checked at default size (not a test): what drawing her eyes does to
the head tracker, the statistical gaze model against rendering on every protocol and input, and
what the eye channel costs.

    .venv/bin/python benchmarks/bench_eyes.py [--seeds 7,0-2] [--statistical 7]

Seed 7 is `make eyes` (runs/eyes/) beside `make all` (runs/default/); seeds 0-2 are
`make eyes-seeds` (runs/eyes-seeds/seed-N/) beside `make seeds` (runs/seeds/seed-N/). Run those
first. Per seed:

- **her eyes drawn**: the eyes run's first `collect.samples_per_subject` of the paper's points per
  caregiver (100) are the head-only run's episodes -- the same draws, the same camera noise --
  with her eyes drawn and her skull turning with her head; the head poses Nico tracked there,
  against each other and against the truth;
- **statistical against rendered**: on the eyes run's babbling, reach model and pointing,
  collect-headpose again with `collect.perception=statistical`, then train-rbfn and evaluate
  (closed loop and Bayes cut: they are not part of the check); each protocol's RBFN accuracy for
  each input beside the rendered one and its 95% re-split interval, and the gaze reading's error;
- **cost**: collect-headpose's and evaluate's compute in both runs.

`--statistical` names the seeds whose statistical run is made (default 7: each costs a
collection). Writes benchmarks/results/eyes.yaml (docs/measurements.md reads it), keeping the
seeds measured before that this run does not measure again.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import yaml

from jattn.sweep.spec import parse_seeds

RUNS = Path("runs")
OUT = Path("benchmarks/results/eyes.yaml")
PROTOCOLS = ("same_subject", "cross_subject", "mixed", "moved_seat")
EVALUATE = ["--set", "evaluate.closed_loop_trials=0", "--set", "evaluate.bayes_draws=20",
            "--set", "evaluate.bayes_test_poses=60"]


def _header(run: Path, artifact: str) -> dict:
    return yaml.safe_load((run / f"{artifact}.yaml").read_text())


def _runs(seed: int) -> tuple[Path, Path]:
    """(the head-only run, the eyes run) of a seed."""
    if seed == 7:
        return RUNS / "default", RUNS / "eyes"
    return RUNS / "seeds" / f"seed-{seed}", RUNS / "eyes-seeds" / f"seed-{seed}"


def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0)))


def eyes_drawn(head_only: Path, eyes: Path) -> dict:
    """The head tracker on the same episodes with and without her eyes drawn."""
    before, after = (dict(np.load(run / "headpose.npz")) for run in (head_only, eyes))
    first = int(_header(head_only, "headpose")["config"]["collect"]["samples_per_subject"])
    rows_before, rows_after = [], []
    for k in range(len(before["subject_names"])):
        rows_before += list(np.flatnonzero((before["subject"] == k) & (before["split"] == 0))[:first])
        rows_after += list(np.flatnonzero((after["subject"] == k) & (after["split"] == 0))[:first])
    rows_before, rows_after = np.array(rows_before), np.array(rows_after)
    same = (np.array_equal(before["intended_toy"][rows_before], after["intended_toy"][rows_after])
            and np.allclose(before["delay_true_s"][rows_before], after["delay_true_s"][rows_after]))
    both = before["sample_valid"][rows_before] & after["sample_valid"][rows_after]
    a, b = before["head_pose"][rows_before][both], after["head_pose"][rows_after][both]
    truth = after["head_true_at_sample"][rows_after][both]
    moved = _angle_deg(a, b)

    def rms(values: np.ndarray) -> float:
        return float(np.sqrt(np.mean(values**2)))

    return {"episodes": int(len(rows_before)), "same_episodes": bool(same), "both_tracked": int(both.sum()),
            "tracked_before_rate": float(before["sample_valid"][rows_before].mean()),
            "tracked_after_rate": float(after["sample_valid"][rows_after].mean()),
            "sample_moved_deg_median": float(np.median(moved)),
            "sample_moved_deg_p95": float(np.percentile(moved, 95)),
            "error_deg_rms_without_eyes": rms(_angle_deg(a, truth)),
            "error_deg_rms_with_eyes": rms(_angle_deg(b, truth))}


def statistical(eyes: Path, seed: int) -> dict:
    """The eyes run again in the statistical mode: every protocol and input beside rendered's."""
    run = RUNS / "bench-eyes" / f"seed-{seed}"
    shutil.rmtree(run, ignore_errors=True)
    run.mkdir(parents=True)
    for artifact in ("babble", "reach_model", "pointing"):
        for suffix in (".npz", ".yaml"):
            shutil.copy(eyes / f"{artifact}{suffix}", run)
    common = ["--config", "configs/eyes.yaml", "--run", f"bench-eyes/seed-{seed}", "--seed", str(seed),
              "--quiet", "--set", "collect.perception=statistical"]
    began = time.perf_counter()
    for stage, extra in (("collect-headpose", []), ("train-rbfn", []), ("evaluate", EVALUATE)):
        subprocess.run([sys.executable, "-m", "jattn", stage, *common, *extra], check=True)
    rendered, drawn = _header(eyes, "evaluation")["metrics"], _header(run, "evaluation")["metrics"]
    heads = _header(eyes, "headpose")["metrics"], _header(run, "headpose")["metrics"]
    row: dict = {"wall_s": round(time.perf_counter() - began, 1),
                 "gaze_error_deg_rms": {"rendered": heads[0]["gaze_error_deg_rms"],
                                        "statistical": heads[1]["gaze_error_deg_rms"]},
                 "gaze_read_rate": {"rendered": heads[0]["gaze_read_rate"],
                                    "statistical": heads[1]["gaze_read_rate"]}}
    for kind, protocols in rendered["by_input"].items():
        for protocol in PROTOCOLS:
            reference, other = protocols[protocol]["rbfn"], drawn["by_input"][kind][protocol]["rbfn"]
            interval = [reference["ci_low"], reference["ci_high"]]
            inside = interval[0] <= other["accuracy"] <= interval[1]
            row[f"{kind}/{protocol}"] = {"rendered": reference["accuracy"], "rendered_interval": interval,
                                         "statistical": other["accuracy"], "inside": inside}
            print(f"seed {seed} {kind:>9} {protocol:>13}: rendered {100 * reference['accuracy']:.1f}% "
                  f"[{100 * interval[0]:.1f}, {100 * interval[1]:.1f}], "
                  f"statistical {100 * other['accuracy']:.1f}% "
                  f"({'inside' if inside else 'OUTSIDE'})")
    return row


def cost(head_only: Path, eyes: Path) -> dict:
    return {stage: {"head_only_s": _header(head_only, stage)["compute_wall_s"],
                    "eyes_s": _header(eyes, stage)["compute_wall_s"]} for stage in ("headpose", "evaluation")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="7,0-2")
    parser.add_argument("--statistical", default="7", help="the seeds whose statistical run is checked too")
    args = parser.parse_args()
    checked = set(parse_seeds(args.statistical)) if args.statistical else set()  # "": none
    # The seeds measured before stay, those measured now replace theirs: the file is every seed's.
    summary = {name: row for name, row in (yaml.safe_load(OUT.read_text()) if OUT.is_file() else {}).items()
               if name.startswith("seed-")}
    for seed in parse_seeds(args.seeds):
        head_only, eyes = _runs(seed)
        for run in (head_only, eyes):
            if not (run / "evaluation.yaml").is_file():
                sys.exit(f"error: {run}/evaluation.yaml not found: run `make all`, `make seeds`, `make eyes` "
                         "and `make eyes-seeds` first")
        drawn = eyes_drawn(head_only, eyes)
        print(f"seed {seed}: her eyes drawn moved the head samples by "
              f"{drawn['sample_moved_deg_median']:.2f} deg median; head error rms "
              f"{drawn['error_deg_rms_without_eyes']:.2f} -> "
              f"{drawn['error_deg_rms_with_eyes']:.2f} deg")
        row = {"eyes_drawn": drawn, "cost": cost(head_only, eyes)}
        if seed in checked:
            row["statistical"] = statistical(eyes, seed)
        elif "statistical" in summary.get(f"seed-{seed}", {}):
            row["statistical"] = summary[f"seed-{seed}"]["statistical"]  # measured before, on these runs
        summary[f"seed-{seed}"] = row
    checks = [value["inside"] for row in summary.values() for value in row.get("statistical", {}).values()
              if isinstance(value, dict) and "inside" in value]
    print(f"statistical inside the rendered interval: {sum(checks)} of {len(checks)}")
    summary["inside"] = {"count": int(sum(checks)), "of": len(checks)}
    OUT.write_text(yaml.safe_dump(summary, sort_keys=False))
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
