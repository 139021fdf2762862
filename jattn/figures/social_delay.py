"""Fig. 4 (head velocity around a point, three subjects) and Fig. 5 (delay histogram), from
``headpose.npz``."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.figures.plots import pyplot, save
from jattn.learning.social_delay import box_filter, head_speed_deg_s

WINDOW_S = 12.0  # the paper's 12 s windows at 10 fps
BEFORE_S = 2.0


def fig4(headpose: Artifact, path: Path, box_frames: int = 20) -> Path:
    """Velocity of one episode for each of (up to) three subjects -- M, P, L when present: the
    subject's typical episode, the one whose true delay is nearest that subject's median."""
    arrays = headpose.arrays
    names = [str(n) for n in arrays["subject_names"]]
    shown = [n for n in ("M", "P", "L") if n in names] or names[:3]
    plt = pyplot()
    figure, axes = plt.subplots(len(shown), 1, figsize=(6.4, 2.2 * len(shown)), sharex=True,
                                squeeze=False)
    starts = arrays["frame_start"]
    for axis, name in zip(axes[:, 0], shown, strict=True):
        episode = typical_episode(arrays, names.index(name))
        frames = slice(starts[episode], starts[episode + 1])
        times = arrays["times_s"][frames] - arrays["start_s"][episode] + BEFORE_S
        speed = head_speed_deg_s(arrays["tracked_head_pose"][frames])
        axis.plot(times, speed, color="black", lw=0.8, label="head speed (tracked)")
        axis.plot(times, box_filter(speed, box_frames), color="tab:blue", lw=1.6,
                  label=f"{box_frames}-frame box filter")
        complete = arrays["complete_s"][episode] - arrays["start_s"][episode] + BEFORE_S
        axis.axvline(complete, color="red", lw=1.2, label="arm stops")
        axis.set_xlim(0, WINDOW_S)
        axis.set_ylabel("deg/s")
        still = headpose.metrics.get("rest_speed_deg_s_by_subject", {}).get(name)
        threshold = "" if still is None else f"; Nico's still: under {still:.1f} deg/s on a 5-frame mean"
        axis.set_title(f"subject {name}: delay {arrays['delay_estimated_s'][episode]:.2f} s "
                       f"(true {arrays['delay_true_s'][episode]:.2f} s){threshold}", fontsize=9)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel(f"time (s), pointing starts at {BEFORE_S:.0f} s")
    figure.suptitle("Fig. 4: how subjects respond to Nico's point", fontsize=10)
    return save(figure, path)


def typical_episode(arrays: dict[str, np.ndarray], subject: int) -> int:
    """Subject ``subject``'s typical episode: the one whose true delay is nearest her median (the
    one Fig. 4 shows, and ``jattn video`` films by default)."""
    mine = np.flatnonzero(arrays["subject"] == subject)
    delays = arrays["delay_true_s"][mine]
    return int(mine[np.argmin(np.abs(delays - np.median(delays)))])


def fig5(headpose: Artifact, path: Path, paper_mean_s: float = 2.08, paper_sd_s: float = 0.67) -> Path:
    """Histogram of the estimated delays with a Gaussian fit; the true delays as an outline."""
    from scipy.stats import norm

    arrays = headpose.arrays
    estimated = arrays["delay_estimated_s"][np.isfinite(arrays["delay_estimated_s"])]
    mean, sd = norm.fit(estimated)
    plt = pyplot()
    figure, axis = plt.subplots(figsize=(6.4, 3.6))
    bins = np.arange(np.floor(estimated.min() * 4) / 4, estimated.max() + 0.25, 0.25)
    axis.hist(estimated, bins=bins, density=True, color="tab:blue", alpha=0.6,
              label=f"estimated from tracking (n={len(estimated)})")
    axis.hist(arrays["delay_true_s"], bins=bins, density=True, histtype="step", color="black",
              label="true (simulator)")
    grid = np.linspace(bins[0], bins[-1], 200)
    axis.plot(grid, norm.pdf(grid, mean, sd), color="tab:red",
              label=f"Gaussian fit: mean {mean:.2f} s, sd {sd:.2f} s")
    axis.plot(grid, norm.pdf(grid, paper_mean_s, paper_sd_s), color="grey", ls="--",
              label=f"paper: mean {paper_mean_s} s, sd {paper_sd_s} s")
    axis.set_xlabel("social delay: arm stops -> middle of the still dwell on the toy (s)")
    axis.set_ylabel("density")
    axis.legend(fontsize=7)
    axis.set_title("Fig. 5: response delays", fontsize=10)
    return save(figure, path)


def draw(config: Config, artifacts: dict[str, Artifact], run_dir: Path) -> list[Path]:
    """The ``collect-headpose`` stage's figures: Figs 4 and 5."""
    headpose, folder = artifacts["headpose"], run_dir / "figures"
    return [fig4(headpose, folder / "fig4.png", config.collect.box_filter_frames),
            fig5(headpose, folder / "fig5.png")]
