"""``train-rbfn``: the joint-attention networks Nico uses (paper III-B), from its own samples.

One network per subject from all of that subject's own samples (what Nico knows
after pointing 100 times for one person; the closed loop uses it), and one from
``rbfn.mixed_train_samples`` drawn evenly from the five own sets (the mixed network
of Figs 6c and 7). Each is head pose -> perceived toy position, its (spread, goal)
chosen by cross-validation within its own training rows; the CV surfaces are saved.
``evaluate`` retrains the same way on its repeated splits.
"""

from __future__ import annotations

import numpy as np

from jattn.artifacts.headpose import Samples, check_mixed_training, mixed_training_rows
from jattn.artifacts.rbfn import MIXED
from jattn.artifacts.store import Artifact
from jattn.config import Config, RbfnConfig
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.core.seeding import generator
from jattn.learning.attention import Selection, predict_toy, train_on


def run(config: Config, headpose: Artifact,
        progress: Progress = no_progress) -> tuple[dict[str, np.ndarray], dict]:
    """Train and pack the networks.

    Returns:
        arrays: ``network_name`` (K,), ``network_spread``/``network_goal`` (K,),
        ``unit_start`` (K+1) into ``centers`` and ``weights`` (units, 3), ``intercept`` (K, 3),
        ``train_start`` (K+1) into ``train_rows`` (headpose rows each was trained on),
        ``cv_accuracy``/``cv_mse`` (K, spreads, goals), ``spreads``, ``goals``.
        metrics: per network its pair, units, CV accuracy and training accuracy.
    """
    settings = config.rbfn
    samples = Samples.from_arrays(headpose.arrays)
    rng = generator(config.run.seed, "train-rbfn")
    training = {name: samples.own_rows(k) for k, name in enumerate(samples.subject_names)}
    for name, rows in training.items():
        if len(rows) < 2:
            raise InputError(f"headpose.npz: subject {name!r} has {len(rows)} valid samples; a network "
                             "needs at least 2 (collect.samples_per_subject)")
    check_mixed_training(samples, settings.mixed_train_samples)
    training[MIXED] = mixed_training_rows(samples, settings.mixed_train_samples, rng)
    selections = {}
    for index, (name, rows) in enumerate(training.items()):
        selections[name] = train_on(samples, rows, settings, rng)
        progress(index + 1, len(training))
    return _pack(training, selections, settings), _metrics(samples, training, selections)


def _pack(training: dict[str, np.ndarray], selections: dict[str, Selection],
          settings: RbfnConfig) -> dict[str, np.ndarray]:
    chosen = list(selections.values())
    units = [len(s.network.centers_) for s in chosen]
    return {
        "network_name": np.array(list(selections)),
        "network_spread": np.array([s.spread for s in chosen]),
        "network_goal": np.array([s.goal for s in chosen]),
        "unit_start": np.concatenate([[0], np.cumsum(units)]).astype(np.int64),
        "centers": np.concatenate([s.network.centers_ for s in chosen]),
        "weights": np.concatenate([s.network.weights_ for s in chosen]),
        "intercept": np.array([s.network.intercept_ for s in chosen]),
        "train_start": np.concatenate([[0], np.cumsum([len(r) for r in training.values()])]).astype(np.int64),
        "train_rows": np.concatenate(list(training.values())).astype(np.int64),
        "cv_accuracy": np.array([s.accuracy_surface for s in chosen]),
        "cv_mse": np.array([s.mse_surface for s in chosen]),
        "spreads": np.array(settings.spreads, dtype=float),
        "goals": np.array(settings.goals, dtype=float),
    }


def _metrics(samples: Samples, training: dict[str, np.ndarray],
             selections: dict[str, Selection]) -> dict:
    def describe(name: str) -> dict:
        selection, rows = selections[name], training[name]
        return {
            "spread": selection.spread,
            "goal": selection.goal,
            "units": len(selection.network.centers_),
            "samples": len(rows),
            "cv_accuracy": float(selection.accuracy_surface.max()),
            "training_accuracy": float(np.mean(predict_toy(selection.network, samples, rows)
                                               == samples.label[rows])),
        }

    networks = {name: describe(name) for name in selections}
    return {
        "networks": len(networks),
        "mixed_cv_accuracy": networks[MIXED]["cv_accuracy"],
        "mixed_spread": networks[MIXED]["spread"],
        "mixed_goal": networks[MIXED]["goal"],
        "by_network": networks,
    }
