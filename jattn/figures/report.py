"""``runs/<run>/report.md``: every number of docs/design.md §8, the paper's beside jattn's, with the figures.

Written by ``jattn evaluate`` from the run's artifacts (their recorded metrics and
config) and ``data/paper.yaml``; nothing here computes a result.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from jattn.artifacts.store import Artifact, atomic_write_bytes, read_header
from jattn.config import Config
from jattn.core.errors import InputError
from jattn.core.paths import data_file
from jattn.core.timing import FRAME_S
from jattn.figures import active_report, inputs_report, learners_report, sweep_report
from jattn.figures.social_delay import WINDOW_S
from jattn.figures.text import percent, percent_interval

PAPER = "paper.yaml"  # in the project's data/
# The default runs of earlier worlds, oldest first, with what made each what it was.
WORLDS = (("earlier world", "earlier_world.yaml",
           "heads that drifted to rest over seconds, Nico told where she sits, toys located once per run"),
          ("noiseless world", "noiseless_world.yaml",
           "the renderer's pixels with no camera sensor, heads perfectly still between movements, "
           "and a fixed threshold for still (`world.camera.noise: 0`, `caregiver.sway_sd_deg: 0`, "
           "`collect.stillness: fixed`)"))
FIGURES = (("fig2.png", "Fig. 2: pointing at the six toys"),
           ("fig4.png", "Fig. 4: head speed around a point, subjects M, P, L"),
           ("fig5.png", "Fig. 5: the social delay"),
           ("fig6.png", "Fig. 6: head-pose clusters (L, P, mixed training set)"),
           ("fig7.png", "Fig. 7: the mixed network on the mixed test set"),
           ("fig8.png", "Fig. 8, measured: the active, passive and reinforcement learners on one world"))


def load_paper(path: Path | None = None) -> dict:
    """The paper's numbers (``data/paper.yaml``)."""
    return _load(path or data_file(PAPER), "the paper's numbers")


def load_worlds(folder: Path | None = None) -> list[dict]:
    """The default runs' numbers in earlier worlds (``data/*_world.yaml``), oldest first, each with
    its ``label`` and ``description``."""
    return [{**_load(folder / name if folder else data_file(name), f"the {label}'s numbers"), "label": label,
             "description": description} for label, name, description in WORLDS]


def _load(path: Path, what: str) -> dict:
    try:
        return yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise InputError(f"{path}: cannot read {what} ({exc}); restore it from git") from exc


def write(run_dir: Path, config: Config, artifacts: dict[str, Artifact], paper: dict,
          worlds: list[dict] | None = None, seeds: dict | None = None, sensitivity: dict | None = None,
          learners: dict | None = None, tuning: dict | None = None, active: dict | None = None) -> Path:
    """Write ``report.md`` for the run from its loaded ``artifacts`` (babble, reach_model,
    pointing, headpose, rbfn, evaluation) and, where given, the summaries of the ``seeds`` and
    ``sensitivity`` sweeps around its config and the records of ``compare-learners`` and
    ``tune-learners`` (``learners.yaml``, ``learners_tuning.yaml``) and ``active`` (``active.yaml``);
    return its path."""
    if artifacts["headpose"].metrics.get("source") == "file":
        path = run_dir / "report.md"
        atomic_write_bytes(path, (_from_file(config, artifacts, paper, run_dir) + "\n").encode())
        return path
    metrics = {
        "babble": artifacts["babble"].metrics,
        "reach": artifacts["reach_model"].metrics,
        "point": artifacts["pointing"].metrics,
        "headpose": artifacts["headpose"].metrics,
        "rbfn": artifacts["rbfn"].metrics,
        "evaluate": artifacts["evaluation"].metrics,
    }
    headpose, evaluation = artifacts["headpose"].arrays, artifacts["evaluation"]
    sections = [
        _header(config, evaluation),
        _paper_table(metrics, artifacts["headpose"], paper, seeds, learners is not None),
        _accuracy_table(metrics["evaluate"], paper),
        _per_subject_table(metrics, headpose),
        _closed_loop(metrics["evaluate"], seeds),
        *filter(None, [inputs_report.section(metrics["headpose"], metrics["evaluate"], paper)]),
        *([_against_earlier(metrics, worlds)] if worlds else []),
        learners_report.section(learners, tuning, paper),
        active_report.section(active),
        sweep_report.sensitivity(sensitivity, paper),
        _subject_model(config),
        _figures(run_dir),
    ]
    path = run_dir / "report.md"
    atomic_write_bytes(path, ("\n\n".join(sections) + "\n").encode())
    return path


def _from_file(config: Config, artifacts: dict[str, Artifact], paper: dict, run_dir: Path) -> str:
    """The report of samples imported from a CSV (``import-headpose``): the protocols only."""
    h, e = artifacts["headpose"].metrics, artifacts["evaluation"].metrics
    lines = [f"# jattn run `{config.run.name}`: head poses from a file", "",
             f"The samples came from `{h['source_csv']}` (sha256 {h['source_csv_sha256'][:12]}...) and its "
             "toys "
             f"from `{h['source_toys']}`: {h['samples']} usable samples of {h['episodes']} rows, imported by "
             "`jattn import-headpose`, not simulated. Accuracies are scored against the toy Nico pointed "
             "at (the file's `toy`); intervals are the central 95% over repeated splits.", "",
             "| protocol | paper | RBFN [95%] | k-NN | SVC (RBF) | logistic |", "|---|---|---|---|---|---|"]
    for protocol in ("same_subject", "cross_subject", "mixed"):
        key = f"{protocol}_accuracy"
        lines.append(f"| {protocol.replace('_', '-')} | {percent(paper[key])} | {_ci(e, key)} | "
                     + " | ".join(_ci(e, f"{key}_{name}") for name in ("knn", "svc", "logistic")) + " |")
    lines += ["", "Same-subject RBFN by subject: " + ", ".join(
        f"{name} {percent(value)}" for name, value in e["same_subject_accuracy_by_subject"].items()) + ".",
        "", "Not measured for data from a file:", ""]
    lines += [f"- {line}" for line in e.get("warnings", [])]
    return "\n".join(lines) + "\n\n" + _figures(run_dir)


def _ci(m: dict, key: str) -> str:
    return percent_interval(m[key], m[key + "_ci_low"], m[key + "_ci_high"])


def _header(config: Config, evaluation: Artifact) -> str:
    git = evaluation.meta.get("git", {})
    commit = git.get("commit", "unknown") if isinstance(git, dict) else "unknown"
    return (f"# jattn run `{config.run.name}`: Doniec, Sun & Scassellati (2006), reproduced\n\n"
            f"Seed {config.run.seed}, code {commit}. Every number below was read from this run's "
            "artifacts (`runs/" + config.run.name + "/*.yaml`); the paper's are from `data/paper.yaml`. "
            "Accuracies are scored against the toy Nico pointed at (its own label, as in the paper); "
            "intervals are the central 95% over repeated splits, the closed loop's a Wilson interval.")


def _paper_table(m: dict, headpose: Artifact, paper: dict, seeds: dict | None = None,
                 learners_measured: bool = False) -> str:
    e, h = m["evaluate"], m["headpose"]
    toys = headpose.arrays["toy_true_m"]
    gaps = np.linalg.norm(toys[:, None] - toys[None], axis=2) + np.eye(len(toys)) * 1e9
    per_subject = headpose.meta["config"]["collect"]["samples_per_subject"]  # as collected
    literature = ("a learner after it measured on this world: see *Fig. 8 measured*" if learners_measured
                  else "not measured in this run (`make fig8`)")
    box_frames = headpose.meta["config"]["collect"]["box_filter_frames"]
    rows = [
        ("babbling samples for reaching", paper["babbling_samples"], m["babble"]["samples"]),
        ("joint-attention samples before training (per subject)", paper["joint_attention_samples"],
         per_subject),
        ("total samples", paper["total_samples"], m["babble"]["samples"] + per_subject),
        ("system rate (Hz)", paper["system_rate_hz"], f"{1 / FRAME_S:.0f}"),
        ("social delay mean (s)", paper["social_delay_mean_s"],
         f"{h['delay_mean_s']:.2f} estimated (simulated truth {h['delay_mean_true_s']:.2f})"),
        ("social delay sd (s)", paper["social_delay_sd_s"],
         f"{h['delay_sd_s']:.2f} estimated (simulated truth {h['delay_sd_true_s']:.2f})"),
        ("extraction after the arm stops (s)", paper["extraction_delay_s"], f"{h['extraction_s']:.2f}"),
        ("velocity box filter (frames)", paper["velocity_box_filter_frames"], box_frames),
        ("Fig. 4 window (s)", paper["velocity_window_s"], f"{WINDOW_S:.0f}"),
        ("same-subject recognition (80/20)", percent(paper["same_subject_accuracy"]),
         _ci(e, "same_subject_accuracy")),
        ("cross-subject recognition", percent(paper["cross_subject_accuracy"]),
         _ci(e, "cross_subject_accuracy")),
        ("mixed, five subjects (100/100)", percent(paper["mixed_accuracy"]), _ci(e, "mixed_accuracy")),
        ("mixed test set misclassified (Fig. 7)", f"{paper['mixed_misclassified']} of 100",
         f"{e['mixed_misclassified']} of {e['mixed_test_samples']}"),
        ("objects", paper["objects"], len(toys)),
        ("neighbour distance (mm)", f"about {1000 * paper['neighbour_distance_m']:.0f}", _spacing_mm(gaps)),
        ("Nagai et al. 2003", f"~{paper['nagai_2003_samples']:,} samples, "
         f"~{percent(paper['nagai_2003_accuracy_3_objects'])} with 3 objects", literature),
        ("Triesch et al. 2006", f"{paper['triesch_2006_time_steps'][0]:,}-"
         f"{paper['triesch_2006_time_steps'][1]:,} time steps", literature),
    ]
    spread = {"social delay mean (s)": ("headpose.delay_mean_s", "s"),
              "same-subject recognition (80/20)": ("evaluation.same_subject_accuracy", "%"),
              "cross-subject recognition": ("evaluation.cross_subject_accuracy", "%"),
              "mixed, five subjects (100/100)": ("evaluation.mixed_accuracy", "%")}
    lines = ["## The paper's numbers (docs/design.md §8)", "", "| quantity | paper | jattn | over seeds |",
             "|---|---|---|---|"]
    lines += [f"| {name} | {ours_paper} | {ours} | "
              f"{sweep_report.over_seeds(seeds, *spread[name]) if name in spread else ''} |"
              for name, ours_paper, ours in rows]
    lines += ["", sweep_report.seeds_note(seeds)]
    lines += ["", f"Also measured: head-pose tracking error {h['headpose_error_deg_rms']:.2f}° rms; "
              f"label noise (the person looked elsewhere than Nico pointed) {percent(h['label_noise_rate'])}; "
              f"pointing error {m['point']['pointing_error_deg_median']:.1f}° median; "
              f"hand localisation {m['babble']['hand_error_mm_median']:.2f} mm median; "
              f"forward model {m['reach']['fk_error_mm_median']:.1f} mm median on fresh poses."]
    return "\n".join(lines)


def _spacing_mm(gaps: np.ndarray) -> str:
    nearest = 1000 * gaps.min(axis=1)
    if np.ptp(nearest) < 0.5:
        return f"{nearest[0]:.0f} from every toy to its nearest neighbour"
    return f"{nearest.min():.0f}-{nearest.max():.0f} to the nearest neighbour"


def _accuracy_table(e: dict, paper: dict) -> str:
    lines = ["## Recognition: the RBFN, scikit-learn peers on the same splits, and two Bayes references", "",
             "| protocol | paper | RBFN [95%] | RBFN vs the toy looked at | k-NN | SVC (RBF) | "
             "logistic | Bayes, true poses | RBFN - that | RBFN - best peer | Bayes, tracker error as noise |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for protocol in ("same_subject", "cross_subject", "mixed"):
        key = f"{protocol}_accuracy"
        peers = [e[f"{key}_{name}"] for name in ("knn", "svc", "logistic")]
        lines.append(
            f"| {protocol.replace('_', '-')} | {percent(paper[key])} | {_ci(e, key)} | "
            f"{percent(e[key + '_vs_attended'])} | " + " | ".join(_ci(e, f"{key}_{name}")
                                                              for name in ("knn", "svc", "logistic"))
            + f" | {percent(e[key + '_bayes'])} | {100 * (e[key] - e[key + '_bayes']):+.1f} pts | "
            f"{100 * (e[key] - max(peers)):+.1f} pts | {percent(e[key + '_bayes_tracker_error'])} |")
    lines += ["", "*Bayes, true poses* is the accuracy of the Bayes rule that knows the subject model, on "
              "the caregivers' *true* head poses plus the tracker's frame-to-frame jitter (Monte Carlo; "
              "`jattn/evaluation/bayes.py`): a subject-aware, noise-free reference. It is not a strict "
              "upper bound -- the tracker's distortion depends on where she sits, not on the pose "
              "alone, so in the mixed protocol it can tell something about who is looking, and the "
              "Monte Carlo estimate errs low. *Tracker error as noise* treats the tracker's whole error "
              "as random: what a learner with too few samples to learn the distortion faces, the "
              "realistic ceiling (a model too: a learner can beat it where the distortion is learnable)."]
    return "\n".join(lines)


def _per_subject_table(m: dict, headpose: dict) -> str:
    e, h = m["evaluate"], m["headpose"]
    lines = ["## By subject", "",
             "| subject | style | head share | latency mean (s) | delay estimated (s) | head short of rest "
             "at extraction (deg) | same-subject RBFN | Bayes, true poses | tracker error as noise | "
             "closed-loop success |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for k, name in enumerate(str(n) for n in headpose["subject_names"]):
        lines.append(
            f"| {name} | {headpose['subject_style'][k]} | {headpose['subject_head_share'][k]:.2f} | "
            f"{headpose['subject_latency_mean_s'][k]:.2f} | {h['delay_mean_s_by_subject'][name]:.2f} | "
            f"{e['extraction_shortfall_deg_by_subject'][name]:.1f} | "
            f"{percent(e['same_subject_accuracy_by_subject'][name])} | "
            f"{percent(e['bayes_by_subject'][name])} | "
            f"{percent(e['bayes_tracker_error_by_subject'][name])} | "
            f"{percent(e['closed_loop_success_by_subject'].get(name, float('nan')))} |")
    lines += ["", "The networks learned head poses taken at the extraction delay; the closed loop reads the "
              "caregiver once her head has settled. Where the head is still short of rest at extraction "
              "(median angle, from the simulator), settled poses look farther along than anything "
              "in training, and the network answers with a toy behind hers."]
    return "\n".join(lines)


def _closed_loop(e: dict, seeds: dict | None = None) -> str:
    if not e["closed_loop_trials"]:
        return "## Closed-loop joint attention\n\nNot run (`evaluate.closed_loop_trials: 0`)."
    return "\n".join([
        "## Closed-loop joint attention", "",
        f"{e['closed_loop_trials']} trials: the caregiver looks at a toy of her choosing; Nico reads her "
        f"settled head pose, selects the nearest toy to the network's answer, foveates and points at it.",
        "",
        "- success (the toy Nico selected is hers), with her own network: "
        + percent_interval(e["closed_loop_success_rate"], e["closed_loop_success_ci_low"],
                           e["closed_loop_success_ci_high"]),
        "- the same trials read by the mixed network (Nico does not know who sits there): "
        + percent_interval(e["closed_loop_success_rate_mixed_network"], e["closed_loop_success_mixed_ci_low"],
                           e["closed_loop_success_mixed_ci_high"]),
        f"- an observer reads Nico's point as her toy: {percent(e['closed_loop_pointing_success_rate'])}",
        f"- her head never settled within the watch: {percent(e['closed_loop_unsettled_rate'])}",
        f"- reading time after she decides: {e['closed_loop_settle_s_median']:.2f} s median; "
        f"foveation error {e['foveation_error_deg_median']:.2f}° median",
        f"- over seeds (as in the protocol table): own network "
        f"{sweep_report.over_seeds(seeds, 'evaluation.closed_loop_success_rate')}, mixed network "
        f"{sweep_report.over_seeds(seeds, 'evaluation.closed_loop_success_rate_mixed_network')}",
    ])


def _against_earlier(m: dict, worlds: list[dict]) -> str:
    """This run beside the default runs of earlier worlds (``data/*_world.yaml``), oldest first."""
    e, h = m["evaluate"], m["headpose"]

    def interval(triple: list[float] | None) -> str:
        return "not measured" if triple is None else percent_interval(*triple)

    def number(world: dict, key: str, digits: int = 2) -> str:
        return "not measured" if world.get(key) is None else f"{world[key]:.{digits}f}"

    def pair(world: dict, first: str, second: str, fmt=lambda v: f"{v:.2f}") -> str:
        return f"{fmt(world[first])} / {fmt(world[second])}"

    rows = [
        ("head turn, peak speed (deg/s, median)", [w["head_peak_speed_deg_s"] for w in worlds],
         f"{h['head_peak_speed_deg_s_median']:.0f}"),
        ("head turn, duration (s, median)", [w["head_turn_s"] for w in worlds],
         f"{h['head_turn_s_median']:.2f}"),
        ("social delay, estimated mean / sd (s)", [pair(w, "delay_mean_s", "delay_sd_s") for w in worlds],
         pair(h, "delay_mean_s", "delay_sd_s")),
        ("social delay, true mean / sd (s)", [pair(w, "delay_mean_true_s", "delay_sd_true_s") for w in worlds],
         pair(h, "delay_mean_true_s", "delay_sd_true_s")),
        ("head-pose error, rms (deg)", [number(w, "headpose_error_deg_rms") for w in worlds],
         f"{h['headpose_error_deg_rms']:.2f}"),
        ("head-pose jitter, frame to frame, head not turning (deg rms)",
         [number(w, "headpose_jitter_deg_rms", 3) for w in worlds], number(h, "headpose_jitter_deg_rms", 3)),
        *[(label, [interval(w[key]) for w in worlds], _ci(e, key)) for label, key in (
            ("same-subject recognition", "same_subject_accuracy"),
            ("cross-subject recognition", "cross_subject_accuracy"),
            ("mixed recognition", "mixed_accuracy"))],
        ("closed loop, her own network", [interval(w["closed_loop_success_rate"]) for w in worlds],
         percent_interval(e["closed_loop_success_rate"], e["closed_loop_success_ci_low"],
                          e["closed_loop_success_ci_high"])),
        ("closed loop, the mixed network", [interval(w.get("closed_loop_success_rate_mixed_network"))
                                            for w in worlds],
         percent_interval(e["closed_loop_success_rate_mixed_network"], e["closed_loop_success_mixed_ci_low"],
                          e["closed_loop_success_mixed_ci_high"])),
        ("mixed test set misclassified", [f"{w['mixed_misclassified']} of 100" for w in worlds],
         f"{e['mixed_misclassified']} of {e['mixed_test_samples']}"),
        ("Bayes, true poses: same-subject / mixed",
         [pair(w, "same_subject_accuracy_bayes", "mixed_accuracy_bayes", percent) for w in worlds],
         pair(e, "same_subject_accuracy_bayes", "mixed_accuracy_bayes", percent)),
    ]
    lines = ["## Against earlier worlds", ""]
    lines += [f"- *{w['label']}* (git {w['commit']}): {w['description']}" for w in worlds]
    lines += ["", "Nothing in the current world was set toward the paper's accuracies.", "",
              "| | " + " | ".join(w["label"] for w in worlds) + " | this run |",
              "|---|" + "---|" * (len(worlds) + 1)]
    lines += [f"| {label} | " + " | ".join(old) + f" | {new} |" for label, old, new in rows]
    return "\n".join(lines)


def _subject_model(config: Config) -> str:
    caregiver = config.caregiver
    return "\n".join([
        "## How the simulated subjects were set", "",
        "The subject model (`jattn/world/subjects.py`, values and sources in `configs/default.yaml`) "
        "comes from the paper's human measurements and the literature. Parts of it were changed "
        "after an accuracy of this pipeline had been seen, each for a reason that is not that "
        "accuracy, and said here:",
        "",
        f"- head turns: minimum-jerk movements on the head main sequence ({caregiver.turn_base_s:g} s + "
        f"{1000 * caregiver.turn_s_per_deg:g} ms/deg, ~15% spread; Zangemeister, Jones & Stark 1981; "
        "Guitton & Volle 1987). This replaced turns stretched to come to rest at a drawn delay "
        "(3.5-7.4 s drifts at 2-15 deg/s, nothing like a person) after the accuracies of the "
        "earlier model had been reported;",
        "- when heads move: a latency per response after the cue of the subject's style (Fig. 4: M "
        "after the arm starts, P's second step and L after it stops); the five latencies were set so "
        "that the paper's delay -- the arm's stop to the middle of the still dwell on the toy, where "
        "the 20-frame-smoothed head speed is least -- pools to Fig. 5 (mean 2.08 s, sd 0.67 s), "
        "not toward any accuracy; the split between and within subjects is an assumption;",
        "- dwells: M long, L short (section IV-A);",
        "- the head's share of each gaze shift, 0.35-0.85: head movers and non-movers (Fuller 1992; "
        "Goossens & Van Opstal 1997); seats a few cm apart: a modelling choice;",
        f"- which toy the person looks at: the toy nearest in angle to Nico's shoulder-hand ray, a coin "
        f"flip within {caregiver.ambiguity_deg:g}° (observers' ~3° bias reading points, Bangerter & "
        "Oppenheimer 2006). This rule replaced distance-from-the-ray while the evaluation was being built, "
        "because distance handed far-toy points to the near pig (13% label noise); a preliminary "
        "accuracy had been seen before the change.",
    ])


def _figures(run_dir: Path) -> str:
    lines = ["## Figures", ""]
    for name, caption in FIGURES:
        if (run_dir / "figures" / name).is_file():
            lines += [f"![{caption}](figures/{name})", "", f"*{caption}*", ""]
        else:
            lines += [f"*{caption}: not drawn in this run*", ""]
    return "\n".join(lines).rstrip()


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    """``report.md`` (after the ``evaluate`` stage, from every artifact of the run)."""
    runs = run_dir.parent
    return [write(run_dir, config, artifacts, load_paper(), load_worlds(),
                  sweep_report.load(runs, sweep_report.SEEDS, config.run.name),
                  sweep_report.load(runs, sweep_report.SENSITIVITY, config.run.name),
                  *(_record(run_dir, name) for name in ("learners", "learners_tuning", "active")))]


def _record(run_dir: Path, name: str) -> dict | None:
    """A stage's ``runs/<run>/<name>.yaml`` (header and metrics) if it exists and reads; else None:
    the report then says how to measure it."""
    record = read_header(run_dir, name)
    return record if isinstance(record, dict) and "metrics" in record else None
