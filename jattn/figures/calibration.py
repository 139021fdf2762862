"""The calibration's figure: the worlds not ruled out, parameter by parameter and in pairs, with the
base world and the fitted one marked (``jattn calibrate``; docs/calibration.md)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from jattn.figures.plots import pyplot, save


def draw(names: list[str], lows: list[float], highs: list[float], defaults: list[float],
         arrays: dict[str, np.ndarray], title: str, path: Path) -> Path:
    """A corner plot over the parameters' ranges: on the diagonal the share of candidate worlds
    not ruled out along each parameter; below it, where the worlds not ruled out lie in each pair
    (shaded by how many), the design points (dots), the base world (green star) and the fitted
    world (red cross)."""
    plt = pyplot()
    d = len(names)
    low, high = np.array(lows), np.array(highs)
    values = lambda unit: low + np.atleast_2d(unit) * (high - low)  # noqa: E731
    passed = values(arrays["not_ruled_out_unit"]) if len(arrays["not_ruled_out_unit"]) else np.zeros((0, d))
    candidates = values(arrays["candidates_unit"])
    kept = arrays["candidates_implausibility"] <= arrays["cutoff"]
    design, fitted = values(arrays["design_unit"]), values(arrays["fitted_unit"])[0]
    figure, axes = plt.subplots(d, d, figsize=(1.9 * d, 1.9 * d), squeeze=False, layout="constrained")
    bins = 12
    for i in range(d):
        for j in range(d):
            panel = axes[i, j]
            if j > i:
                panel.set_visible(False)
                continue
            if i == j:
                edges = np.linspace(low[i], high[i], bins + 1)
                total, _ = np.histogram(candidates[:, i], edges)
                inside, _ = np.histogram(candidates[kept, i], edges)
                share = np.divide(inside, total, out=np.zeros(bins), where=total > 0)
                panel.stairs(share, edges, fill=True, color="tab:blue", alpha=0.6)
                panel.axvline(defaults[i], color="tab:green", lw=1.2)
                panel.axvline(fitted[i], color="tab:red", lw=1.2, ls="--")
                panel.set_ylim(0, max(0.05, float(share.max()) * 1.1))
                panel.set_yticks([])
            else:
                if len(passed):
                    panel.hist2d(passed[:, j], passed[:, i], bins=bins, cmap="Blues",
                                 range=[[low[j], high[j]], [low[i], high[i]]], cmin=1)
                panel.scatter(design[:, j], design[:, i], s=4, color="grey", alpha=0.6)
                panel.scatter([defaults[j]], [defaults[i]], marker="*", s=70, color="tab:green", zorder=3)
                panel.scatter([fitted[j]], [fitted[i]], marker="X", s=50, color="tab:red", zorder=3)
                panel.set_xlim(low[j], high[j])
                panel.set_ylim(low[i], high[i])
            panel.tick_params(labelsize=6)
            if i == d - 1:
                panel.set_xlabel(names[j], fontsize=7)
            if j == 0 and i > 0:
                panel.set_ylabel(names[i], fontsize=7)
    figure.suptitle(title, fontsize=9)
    return save(figure, path)
