"""What the network reads, compared (docs/eyes.md): each protocol's accuracy by network input with
its 95% interval, the paper's beside it; and Fig. 6's picture of the mixed training set for each
input -- her head pose, her gaze, where her gaze meets the table. A run that reads only her head
(the paper's, ``eyes.read: false``) draws the head's bars and panel alone."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from jattn.artifacts.headpose import INPUTS, network_input
from jattn.artifacts.rbfn import MIXED, training_rows
from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.figures.attention import toy_colours
from jattn.figures.plots import pyplot, save
from jattn.figures.report import load_paper

PROTOCOLS = (("same_subject", "same subject"), ("cross_subject", "cross subject"), ("mixed", "mixed"),
             ("closed_loop", "closed loop"), ("moved_seat", "moved seat"))
COLOURS = {"head": "tab:grey", "head+eyes": "tab:blue", "ray": "tab:green"}
# Each panel's axes: the head's and the gaze's as Fig. 6 (the direction's x and y), the ray's on the table.
AXES = {"head": ((0, 1), "head pose x", "head pose y"), "head+eyes": ((0, 1), "gaze x", "gaze y"),
        "ray": ((0, 2), "X on the table (m)", "Z on the table (m)")}


def _summary(evaluation: Artifact) -> dict[str, dict]:
    """Per input, per protocol: (accuracy, low, high) of the RBFN."""
    metrics = evaluation.metrics
    if "by_input" in metrics:
        return {kind: {protocol: (v["rbfn"]["accuracy"], v["rbfn"]["ci_low"], v["rbfn"]["ci_high"])
                       for protocol, v in protocols.items() if "rbfn" in v}
                for kind, protocols in metrics["by_input"].items()}
    head = {protocol: (metrics[f"{protocol}_accuracy"], metrics[f"{protocol}_accuracy_ci_low"],
                       metrics[f"{protocol}_accuracy_ci_high"]) for protocol, _ in PROTOCOLS[:3]}
    if metrics.get("closed_loop_trials"):
        head["closed_loop"] = (metrics["closed_loop_success_rate"], metrics["closed_loop_success_ci_low"],
                               metrics["closed_loop_success_ci_high"])
    return {"head": head}


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    headpose, rbfn, evaluation = artifacts["headpose"], artifacts["rbfn"], artifacts["evaluation"]
    summary = _summary(evaluation)
    kinds = [kind for kind in INPUTS if kind in summary]
    paper = load_paper()
    plt = pyplot()
    figure = plt.figure(figsize=(4.2 * max(len(kinds), 2), 7.6))
    grid = figure.add_gridspec(2, len(kinds))
    bars = figure.add_subplot(grid[0, :])
    shown = [(key, label) for key, label in PROTOCOLS if any(key in summary[kind] for kind in kinds)]
    width = 0.8 / len(kinds)
    for k, kind in enumerate(kinds):
        x = np.arange(len(shown)) + (k - (len(kinds) - 1) / 2) * width
        values = [summary[kind].get(key, (np.nan, np.nan, np.nan)) for key, _ in shown]
        mean, low, high = (np.array(column, dtype=float) for column in zip(*values, strict=True))
        bars.bar(x, mean, width * 0.92, color=COLOURS[kind], label=kind,
                 yerr=[np.nan_to_num(mean - low), np.nan_to_num(high - mean)], capsize=2, error_kw={"lw": 0.8})
    for j, (key, _) in enumerate(shown):
        if f"{key}_accuracy" in paper:
            bars.plot([j - 0.45, j + 0.45], [paper[f"{key}_accuracy"]] * 2, color="black", lw=1.4,
                      label="the paper (head pose)" if j == 0 else None)
    bars.set_xticks(np.arange(len(shown)), [label for _, label in shown])
    bars.set_ylim(0, 1)
    bars.set_ylabel("recognition rate (RBFN, 95% interval)")
    bars.axhline(1 / len(headpose.arrays["toy_names"]), color="grey", ls=":", lw=0.8)
    bars.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0), title="what the network reads",
                title_fontsize=8)
    rows = training_rows(rbfn.arrays, MIXED)
    colours, labels = toy_colours(headpose), headpose.arrays["intended_toy"]
    for k, kind in enumerate(kinds):
        axis = figure.add_subplot(grid[1, k])
        inputs = network_input(headpose.arrays, kind)[rows]
        (a, b), x_label, y_label = AXES[kind]
        for toy, colour in enumerate(colours):
            chosen = labels[rows] == toy
            axis.scatter(inputs[chosen, a], inputs[chosen, b], s=12, color=colour, edgecolor="black",
                         linewidth=0.3)
        axis.set_xlabel(x_label, fontsize=8)
        axis.set_ylabel(y_label, fontsize=8)
        if kind != "ray":
            axis.invert_yaxis()  # robot Y points down: looking lower is lower on the page
        axis.set_title(f"{kind}: mixed training set, n={len(rows)}", fontsize=9)
    figure.suptitle("What the joint-attention network reads: accuracy by protocol, and the mixed training "
                    "samples by toy", fontsize=10)
    return [save(figure, run_dir / "figures" / "inputs.png")]
