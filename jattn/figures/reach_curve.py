"""Forward-model and reaching error against the babbling budget (from ``reach_curve.npz``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.figures.plots import pyplot, save


def render(curve: Artifact, path: Path) -> Path:
    arrays = curve.arrays
    budgets = arrays["budgets"]
    plt = pyplot()
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    figure, axis = plt.subplots(figsize=(6.4, 4.2))
    series = (("fk_error_mm_median", "forward model, fresh poses", "o-"),
              ("reach_error_mm_median_open_loop", "reaching, model only", "s--"),
              ("reach_error_mm_median", "reaching, visual feedback", "^-"))
    for key, text, style in series:
        values = arrays[key]  # (seeds, budgets)
        centre = np.median(values, axis=0)
        axis.plot(budgets, centre, style, label=text)
        axis.fill_between(budgets, values.min(axis=0), values.max(axis=0), alpha=0.15)
    axis.axvline(120, color="grey", lw=0.8, ls=":")
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.text(120, axis.get_ylim()[0] * 1.15, " the paper's 120", color="grey", fontsize=8)
    axis.xaxis.set_minor_formatter(NullFormatter())
    axis.set_xticks(budgets, [str(b) for b in budgets])
    low, high = axis.get_ylim()
    axis.set_yticks([t for t in (1, 2, 5, 10, 20, 50, 100, 200) if low <= t <= high])
    axis.set_ylim(low, high)
    axis.yaxis.set_major_formatter(ScalarFormatter())
    axis.yaxis.set_minor_formatter(NullFormatter())
    axis.set_xlabel("babbling samples")
    axis.set_ylabel("median error (mm) vs simulator")
    axis.set_title(f"Learning to reach (median over targets; band: range over {values.shape[0]} seeds)",
                   fontsize=10)
    axis.legend(fontsize=8)
    axis.grid(True, which="both", alpha=0.3)
    return save(figure, path)


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    """The ``reach-curve`` stage's figure."""
    return [render(artifacts["reach_curve"], run_dir / "figures" / "reach_curve.png")]
