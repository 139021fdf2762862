"""Fig. 6 (head-pose clusters) and Fig. 7 (the mixed network on the mixed test set), from
``headpose``, ``rbfn`` and ``evaluation`` artifacts."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from jattn.artifacts.rbfn import MIXED, training_rows
from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.figures.plots import pyplot, save


def toy_colours(headpose: Artifact) -> list:
    """Each toy's own colour, as the artifact's recorded world config has it."""
    toys = headpose.meta["config"]["world"]["toys"]
    cycle = ("tab:orange", "tab:pink", "tab:blue", "tab:green", "tab:red", "tab:cyan", "tab:olive",
             "tab:purple")
    # Toys of an imported file need not be the world's: a colour of a fixed cycle for those.
    return [tuple(toys[str(name)]["rgb"]) if str(name) in toys else cycle[k % len(cycle)]
            for k, name in enumerate(headpose.arrays["toy_names"])]


def fig6(headpose: Artifact, rbfn: Artifact, path: Path) -> Path:
    """The first two head-pose components of L, of P (or the first two subjects) and of the
    mixed training set, each sample shaded by the toy Nico pointed at (paper Fig. 6a-c)."""
    arrays = headpose.arrays
    names = [str(name) for name in arrays["subject_names"]]
    shown = [name for name in ("L", "P") if name in names] or names[:2]
    panels = [(f"subject {name}", np.flatnonzero(arrays["sample_valid"] & (arrays["split"] == 0)
                                                 & (arrays["subject"] == names.index(name))))
              for name in shown]
    panels.append((f"mixed training set ({len(names)} subjects)", training_rows(rbfn.arrays, MIXED)))
    colours, toy_names = toy_colours(headpose), [str(n) for n in arrays["toy_names"]]
    plt = pyplot()
    figure, axes = plt.subplots(1, len(panels), figsize=(4.0 * len(panels), 3.8), sharex=True, sharey=True)
    for axis, (title, rows) in zip(np.atleast_1d(axes), panels, strict=True):
        pose, label = arrays["head_pose"][rows], arrays["intended_toy"][rows]
        for toy, colour in enumerate(colours):
            chosen = label == toy
            axis.scatter(pose[chosen, 0], pose[chosen, 1], s=14, color=colour, edgecolor="black",
                         linewidth=0.3, label=toy_names[toy])
        axis.set_title(f"{title}, n={len(rows)}", fontsize=9)
        axis.set_xlabel("head pose x")
        axis.invert_yaxis()  # robot Y points down: looking lower is lower on the page
    np.atleast_1d(axes)[0].set_ylabel("head pose y")
    np.atleast_1d(axes)[-1].legend(fontsize=7, title="toy pointed at", title_fontsize=7)
    figure.suptitle("Fig. 6: the caregivers' head poses, by the toy Nico pointed at", fontsize=10)
    return save(figure, path)


def fig7(headpose: Artifact, evaluation: Artifact, path: Path) -> Path:
    """The mixed network's answers for the mixed test set on the table (X-Z), seen from behind
    Nico as its toy labels read (LL front left ... B at the back); crosshairs at the toys,
    diamonds where the nearest toy is not the one Nico pointed at (paper Fig. 7)."""
    arrays, result = headpose.arrays, evaluation.arrays
    rows = result["mixed_test_rows"]
    predicted, label = result["mixed_predicted_m"], arrays["intended_toy"][rows]
    wrong = result["mixed_predicted_toy"] != label
    colours, toy_names = toy_colours(headpose), [str(n) for n in arrays["toy_names"]]
    plt = pyplot()
    figure, axis = plt.subplots(figsize=(5.6, 5.2))
    for toy, colour in enumerate(colours):
        for missed, marker in ((False, "o"), (True, "D")):
            chosen = (label == toy) & (wrong == missed)
            axis.scatter(predicted[chosen, 0], predicted[chosen, 2], s=28 if missed else 16,
                         marker=marker, color=colour, edgecolor="black", linewidth=0.5 if missed else 0.3)
    # Where the toys are (the simulator's); for samples from a file, where Nico's survey put them.
    where = arrays["toy_true_m"] if "toy_true_m" in arrays else arrays["toy_perceived_m"]
    for toy, position in enumerate(where):
        axis.scatter(position[0], position[2], s=220, marker="+", color="red", linewidth=1.6)
        axis.annotate(toy_names[toy], (position[0], position[2]), textcoords="offset points",
                      xytext=(7, 5), fontsize=8, color="red")
    axis.scatter([], [], marker="o", color="grey", label="classified as pointed")
    axis.scatter([], [], marker="D", color="grey", edgecolor="black", label="misclassified")
    axis.scatter([], [], marker="+", color="red", s=120, label="toy on the table")
    axis.set_xlabel("X (m): Nico's left <-> right")
    axis.set_ylabel("Z (m): near Nico <-> far")
    axis.set_aspect("equal", adjustable="datalim")
    axis.legend(fontsize=7, loc="upper right")
    axis.set_title(f"Fig. 7: mixed test set, {int(wrong.sum())} of {len(rows)} misclassified", fontsize=10)
    return save(figure, path)


def draw_networks(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    """The ``train-rbfn`` stage's figure: Fig. 6."""
    return [fig6(artifacts["headpose"], artifacts["rbfn"], run_dir / "figures" / "fig6.png")]


def draw_evaluation(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    """The ``evaluate`` stage's figure: Fig. 7 (Fig. 8 is ``compare-learners``')."""
    return [fig7(artifacts["headpose"], artifacts["evaluation"], run_dir / "figures" / "fig7.png")]
