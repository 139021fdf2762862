"""``figures/active_curve.png``: same-subject and mixed accuracy against Nico's points per caregiver,
each toy-choice policy against uniform (mean and 95% t-interval over seeds) with the levels
at which they are compared, per seed (dotted), and where the stopping rule stops: Nico's
estimate there against the truth."""

from __future__ import annotations

from pathlib import Path

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.evaluation.intervals import t_interval
from jattn.figures.plots import pyplot, save

COLOURS = {"uniform": "black", "margin": "tab:blue", "committee": "tab:orange", "balanced": "tab:green"}


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    result = artifacts["active"]
    arrays, metrics = result.arrays, result.metrics
    policies = [key[len("same_"):] for key in arrays if key.startswith("same_")]
    x = arrays["checkpoints"]
    plt = pyplot()
    figure, axes = plt.subplots(1, 3, figsize=(13.0, 4.0))
    for axis, kind, title in ((axes[0], "same", "same-subject"), (axes[1], "mixed", "mixed (five caregivers)")):
        for policy in policies:
            per_seed = arrays[f"{kind}_{policy}"]
            per_seed = per_seed.mean(axis=1) if kind == "same" else per_seed  # over caregivers first
            mean, low, high = t_interval(per_seed)
            axis.plot(x, mean, "o-", ms=3, color=COLOURS.get(policy), label=policy)
            axis.fill_between(x, low, high, color=COLOURS.get(policy), alpha=0.12)
        axis.axhline(metrics[f"uniform_{kind}_at_budget"], color="grey", ls="--", lw=1,
                     label=f"uniform at {metrics['budget']}")
        for level in metrics.get(f"levels_{kind}", []):  # where the policies are compared, per seed
            axis.axhline(level, color="grey", ls=":", lw=1)
        axis.set_xscale("log")
        axis.set_ylim(0, 1)
        axis.set_xlabel("Nico's points per caregiver")
        axis.set_ylabel("accuracy on held-out trials")
        axis.set_title(title, fontsize=10)
    axes[0].legend(fontsize=7, loc="lower right")
    axis = axes[2]
    for policy in policies:
        axis.scatter(arrays[f"stop_true_{policy}"].ravel(), arrays[f"stop_estimate_{policy}"].ravel(), s=10,
                     color=COLOURS.get(policy), alpha=0.6, label=policy)
    axis.plot([0, 1], [0, 1], color="grey", lw=1)
    axis.set_xlim(0, 1)
    axis.set_ylim(0, 1)
    axis.set_xlabel("true same-subject accuracy at the stop")
    axis.set_ylabel("Nico's own estimate at the stop")
    axis.set_title("where `estimate` stops (one dot per caregiver and seed)", fontsize=10)
    figure.suptitle(f"Nico chooses its samples: mean and 95% interval over {len(arrays['seeds'])} seeds",
                    fontsize=10)
    return [save(figure, run_dir / "figures" / "active_curve.png")]
