"""``figures/fig8.png``: accuracy against experience for every learner of the race, per setting (paper
Fig. 8, measured), in her gaze events and in her time, the numbers the papers report kept as
markers; ``figures/fig8_control.png``: the 2x2 control (data x learner)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.timing import FRAME_S
from jattn.evaluation.intervals import t_interval
from jattn.figures.plots import pyplot, save
from jattn.figures.report import load_paper
from jattn.race.control import CONTROLS
from jattn.race.experience import experience, raced

# Each raced curve's colour and label, by its key in the learners artifact (a learner added to the
# race's registry without one takes the next colour and its key).
CURVES = {"active": ("tab:blue", "active: Nico points (the paper)"),
          "passive": ("tab:brown", "passive, toys placed anew (after Nagai et al.)"),
          "passive_fixed": ("tab:olive", "passive, toys where they are"),
          "rl": ("tab:green", "reinforcement (after Triesch et al.)"),
          "bandit": ("tab:red", "contextual bandit (LinUCB)")}
SETTING_TITLES = {"same": "same-subject (one learner per caregiver)", "mixed": "mixed (one learner of all)"}
CONTROL_STYLE = {"rbfn_pointing": ("tab:blue", "-", "RBFN on Nico's points (the active learner)"),
                 "network_pointing": ("tab:purple", "-", "passive's network on Nico's points"),
                 "rbfn_gazefollowing": ("tab:blue", "--", "RBFN on gaze-following labels"),
                 "network_gazefollowing": ("tab:purple", "--", "passive's network on gaze-following labels")}


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    arrays = artifacts["learners"].arrays
    return [_learning_curves(arrays, len(config.world.toys), run_dir),
            _control(arrays, len(config.world.toys), run_dir)]


def _band(axis, x: np.ndarray, curves: np.ndarray, colour: str, label: str, style: str = "-") -> None:
    """Mean and 95% interval over seeds; x the mean over seeds of each checkpoint's experience."""
    mean, low, high = t_interval(curves)
    x = np.asarray(x, dtype=float).mean(axis=0) if np.ndim(x) == 2 else np.asarray(x, dtype=float)
    axis.plot(x, mean, "o" + style, color=colour, label=label, ms=3)
    axis.fill_between(x, low, high, color=colour, alpha=0.18)


def _learning_curves(arrays: dict[str, np.ndarray], toys: int, run_dir: Path) -> Path:
    paper, plt = load_paper(), pyplot()
    figure, axes = plt.subplots(2, 2, figsize=(11, 7.2), sharey=True)
    event_s = float(arrays["gaze_event_s"].mean())
    for column, setting in enumerate(("same", "mixed")):
        for row, unit in enumerate(("events", "time")):
            axis = axes[row, column]
            for name, raced_in in raced():
                if raced_in != setting:
                    continue
                colour, label = CURVES.get(name, (None, name))
                x = experience(arrays, name, setting, unit) / (60 if unit == "time" else 1)
                _band(axis, x, arrays[f"accuracy_{name}_{setting}"], colour, label)
            axis.axhline(1 / toys, color="grey", ls=":", lw=1, label=f"chance ({toys} toys)")
            if setting == "mixed":
                scale = 60 if unit == "time" else 1
                axis.scatter([paper["nagai_2003_samples"] * (event_s if unit == "time" else 1) / scale],
                             [paper["nagai_2003_accuracy_3_objects"]], marker="s", color="black",
                             label="Nagai et al. 2003 as reported (3 objects; time at her event length)")
                steps = np.array(paper["triesch_2006_time_steps"], dtype=float)
                span = steps * FRAME_S / 60 if unit == "time" else steps * FRAME_S / event_s
                axis.axvspan(*span, color="tab:grey", alpha=0.12,
                             label="Triesch et al. 2006 as reported (steps)")
            else:
                samples = paper["joint_attention_samples"]
                where = samples * float(arrays["point_s"].mean()) / 60 if unit == "time" else samples
                axis.scatter([where], [paper["same_subject_accuracy"]], marker="^", s=50, color="black",
                             label=f"Doniec et al. 2006 as reported (+{paper['babbling_samples']} babbling)")
            axis.set_xscale("log")
            axis.set_ylim(0, 1.02)
            if row == 0:
                axis.set_title(SETTING_TITLES[setting], fontsize=9)
                axis.set_xlabel("her gaze events (per caregiver in same-subject; a point is one)", fontsize=8)
            else:
                axis.set_xlabel("her time (min): points, events and 10 Hz steps at their measured lengths",
                                fontsize=8)
            if column == 0:
                axis.set_ylabel("accuracy on the same held-out trials")
    handles, labels = axes[0, 1].get_legend_handles_labels()
    more, more_labels = axes[0, 0].get_legend_handles_labels()
    for handle, label in zip(more, more_labels, strict=True):
        if label not in labels:
            handles.append(handle)
            labels.append(label)
    figure.legend(handles, labels, fontsize=7, loc="lower center", ncol=3)
    seeds = len(arrays["seeds"])
    figure.suptitle(f"Fig. 8, measured: mean and 95% interval over {seeds} seeds (each its own caregivers); "
                    f"a point {arrays['point_s'].mean():.1f} s, a gaze event {event_s:.1f} s", fontsize=9)
    figure.tight_layout(rect=(0, 0.1, 1, 0.97))
    return save(figure, run_dir / "figures" / "fig8.png")


def _control(arrays: dict[str, np.ndarray], toys: int, run_dir: Path) -> Path:
    plt = pyplot()
    figure, axis = plt.subplots(figsize=(7.5, 4.2))
    for name in CONTROLS:
        colour, style, label = CONTROL_STYLE[name]
        _band(axis, arrays["checkpoints_active_mixed"], arrays[f"control_{name}"], colour, label, style)
    axis.axhline(1 / toys, color="grey", ls=":", lw=1, label=f"chance ({toys} toys)")
    axis.set_xscale("log")
    axis.set_ylim(0, 1.02)
    axis.set_xlabel("training samples (mixed: all caregivers')")
    axis.set_ylabel("accuracy on the same held-out trials")
    axis.legend(fontsize=7, loc="upper left")
    axis.set_title("Where the gain comes from: data (solid: Nico's points; dashed: gaze-following labels) "
                   "x learner", fontsize=8)
    figure.tight_layout()
    return save(figure, run_dir / "figures" / "fig8_control.png")
