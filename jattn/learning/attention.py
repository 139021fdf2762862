"""The joint-attention mapping: head pose -> attended position -> the nearest toy (paper III-B).

``select_spread_goal`` is the paper's "simultaneous optimization procedure" for the
RBF network's two free parameters: every (spread, goal) pair is scored by k-fold
cross-validation *within the training set* by the accuracy that matters -- the
nearest toy to the predicted position -- with ties broken by the lower mean
squared error of the position, and the best pair is refitted on all of it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.artifacts.headpose import Samples
from jattn.config import RbfnConfig
from jattn.learning.rbfn import RBFNetworkRegressor, fit_goal_path, restore, squared_distances


def nearest_toy(positions_m: np.ndarray, toys_m: np.ndarray) -> np.ndarray:
    """Index of the toy nearest each predicted position (N,)."""
    return np.argmin(np.linalg.norm(positions_m[:, None, :] - toys_m[None, :, :], axis=2), axis=1)


@dataclass(frozen=True)
class Selection:
    """The chosen pair, the network refitted on all training data, and the CV surface."""

    spread: float
    goal: float
    network: RBFNetworkRegressor
    accuracy_surface: np.ndarray  # (len(spreads), len(goals)) CV accuracy
    mse_surface: np.ndarray  # (len(spreads), len(goals)) CV position MSE, m^2


def select_spread_goal(head_pose: np.ndarray, target_m: np.ndarray, toys_m: np.ndarray,
                       spreads: tuple[float, ...], goals: tuple[float, ...], folds: int,
                       rng: np.random.Generator, max_units: int | None = None) -> Selection:
    """Choose (spread, goal) by cross-validation on (head_pose, target_m) only; refit on all."""
    count = len(head_pose)
    folds = min(folds, count)
    if folds < 2:
        raise ValueError(f"{count} samples cannot be cross-validated")
    parts = np.array_split(rng.permutation(count), folds)
    labels = nearest_toy(target_m, toys_m)
    hits = np.zeros((len(spreads), len(goals)), dtype=int)  # counts, so that ties are exact
    squared = np.zeros(hits.shape)
    # The samples' distances to each other, once: no fold, spread or goal changes them, and each
    # entry is what the networks would compute for it themselves.
    apart_sq = squared_distances(head_pose, head_pose)
    for k, test in enumerate(parts):
        train = np.concatenate([part for m, part in enumerate(parts) if m != k])
        train_apart_sq, test_apart_sq = apart_sq[np.ix_(train, train)], apart_sq[np.ix_(test, train)]
        for i, spread in enumerate(spreads):
            for j, net in enumerate(fit_goal_path(head_pose[train], target_m[train], spread, goals,
                                                  max_units, train_apart_sq)):
                predicted = net.predict_at(test_apart_sq[:, net.unit_rows_])
                hits[i, j] += int(np.sum(nearest_toy(predicted, toys_m) == labels[test]))
                squared[i, j] += float(np.sum((predicted - target_m[test]) ** 2))
    accuracy, mse = hits / count, squared / count
    # Best accuracy first, then lowest MSE: lexicographic over the flattened surface.
    order = np.lexsort((mse.ravel(), -accuracy.ravel()))
    i, j = np.unravel_index(order[0], accuracy.shape)
    network = RBFNetworkRegressor(spread=spreads[i], goal=goals[j], max_units=max_units).fit(
        head_pose, target_m)
    return Selection(float(spreads[i]), float(goals[j]), network, accuracy, mse)


def train_on(samples: Samples, rows: np.ndarray, settings: RbfnConfig,
             rng: np.random.Generator) -> Selection:
    """The RBFN for these training rows, (spread, goal) chosen by CV within them alone."""
    return select_spread_goal(samples.head_pose[rows], samples.target_m[rows], samples.toys_m,
                              settings.spreads, settings.goals, settings.folds, rng, settings.max_units)


def predict_toy(network: RBFNetworkRegressor, samples: Samples, rows: np.ndarray) -> np.ndarray:
    """The toy each head pose is taken to look at: the nearest perceived toy to the prediction."""
    return nearest_toy(network.predict(samples.head_pose[rows]), samples.toys_m)


def networks_from_arrays(arrays: dict[str, np.ndarray]) -> dict[str, RBFNetworkRegressor]:
    """The networks of an ``rbfn`` artifact by name."""
    units, networks = arrays["unit_start"], {}
    for k, name in enumerate(arrays["network_name"]):
        part = slice(units[k], units[k + 1])
        networks[str(name)] = restore(arrays["network_spread"][k], arrays["network_goal"][k],
                                      arrays["centers"][part], arrays["weights"][part],
                                      arrays["intercept"][k])
    return networks
