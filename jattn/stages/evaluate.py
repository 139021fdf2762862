"""``evaluate``: the paper's protocols (IV-B), scikit-learn peers, the Bayes bound, the closed loop.

Protocols (``evaluation/protocols.py``), each over ``evaluate.repeats`` fresh splits,
with the RBFN retrained by ``train-rbfn``'s procedure and the peers tuned on the
same training rows: same-subject (80/20 within each subject, averaged), cross-subject
(trained on one subject's 80, tested on each other subject's own set, averaged over
ordered pairs) and mixed (100 drawn evenly from the own sets, tested on a bootstrap
resample of the independent mixed test set, so that test sampling enters the
interval as it does in the other two). Accuracy is scored against the toy Nico
pointed at (its label) and, beside it, against the toy the person looked at.
Intervals are the central 95% over repeats. The bound is the Bayes-optimal rule of
the subject model (``evaluation/bayes.py``). The closed loop uses ``train-rbfn``'s
per-subject networks (``evaluation/closed_loop.py``); Fig. 7 its mixed network.
"""

from __future__ import annotations

import os
import time

import numpy as np
from joblib import Parallel, delayed

from jattn.artifacts.headpose import (
    INPUTS,
    Samples,
    extraction_frame,
    input_slug,
    input_suffix,
    mixed_training_rows,
)
from jattn.artifacts.rbfn import MIXED
from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.cores import Leased
from jattn.core.errors import InputError
from jattn.core.geometry import angle_deg
from jattn.core.progress import Progress, no_progress
from jattn.core.streams import bayes_references, evaluate_repeat, input_networks
from jattn.evaluation import closed_loop
from jattn.evaluation.bayes import bayes_accuracy
from jattn.evaluation.intervals import percentile_interval, wilson_interval
from jattn.evaluation.peers import PEERS, fit_peer
from jattn.evaluation.protocols import check_sizes, same_subject_split
from jattn.learning.attention import networks_from_arrays, predict_toy, train_on
from jattn.learning.rbfn import RBFNetworkRegressor

METHODS = ("rbfn", *PEERS)
PROTOCOLS = ("same_subject", "cross_subject", "mixed")
SUMMARY = ("same_subject_accuracy", "cross_subject_accuracy", "mixed_accuracy", "same_subject_accuracy_bayes",
           "mixed_accuracy_bayes", "mixed_misclassified", "closed_loop_success_rate")


def run(config: Config, headpose: Artifact, rbfn: Artifact, reach_model: Artifact | None,
        jobs: int | None = None, progress: Progress = no_progress) -> tuple[dict[str, np.ndarray], dict]:
    settings = config.evaluate
    jobs = jobs or min(2, os.cpu_count() or 1)
    # With her gaze read, every input is scored on the samples all of them can read.
    inputs = INPUTS if config.eyes.read and "gaze_pose" in headpose.arrays else ("head",)
    samples = Samples.from_arrays(headpose.arrays, common=len(inputs) > 1)
    check_sizes(samples, settings.same_subject_train, settings.same_subject_test,
                config.rbfn.mixed_train_samples)
    subjects = len(samples.subject_names)
    steps = settings.repeats * len(inputs) + 1 + settings.closed_loop_trials * subjects
    began = time.perf_counter()
    arrays = _protocols(config, samples, jobs, lambda done: progress(done, steps))
    for k, kind in enumerate(inputs[1:], start=1):
        other = Samples.from_arrays(headpose.arrays, kind, common=True)
        scored = _protocols(config, other, jobs, lambda done, k=k: progress(k * settings.repeats + done, steps))
        arrays.update({_suffixed(name, kind): values for name, values in scored.items()})
    protocols_s = time.perf_counter() - began

    from_file = headpose.metrics.get("source") == "file"  # import-headpose: no simulator behind it
    if not from_file and reach_model is None:
        raise InputError("reach_model.npz not found; run `jattn train-reach` first (the closed loop "
                         "points with it)")
    source = headpose.metrics.get("source_csv")
    skipped = [f"{what}: skipped, the samples came from {source} ({why})"
               for what, why in (("the Bayes references", "they need the model of the people the data "
                                  "were drawn from"),
                                 ("the closed loop", "it needs the simulated caregivers"),
                                 ("scoring against the toy she looked at", "the file says only what Nico "
                                  "pointed at"),
                                 ("the extraction shortfall", "it needs the true head traces"))
               ] if from_file else []
    if not from_file:
        for kind in inputs:
            rng = bayes_references(config.run.seed, kind)
            bayes = bayes_accuracy(headpose.arrays, config.caregiver, settings.bayes_draws,
                                   settings.bayes_test_poses, rng, kind)
            for noise, suffix in (("jitter", ""), ("error", "_tracker_error")):
                suffix += input_suffix(kind)
                arrays[f"bayes{suffix}_same_subject"] = bayes[noise].same_subject
                arrays[f"bayes{suffix}_mixed"] = np.array(bayes[noise].mixed)
                arrays[f"bayes{suffix}_cross_subject"] = bayes[noise].cross_subject  # [trained on, tested on]
    progress(settings.repeats * len(inputs) + 1, steps)

    networks = networks_from_arrays(rbfn.arrays)
    test = samples.mixed_test_rows()
    arrays["mixed_test_rows"] = test
    arrays["mixed_predicted_m"] = networks[MIXED].predict(samples.head_pose[test])
    arrays["mixed_predicted_toy"] = predict_toy(networks[MIXED], samples, test)

    began_loop = time.perf_counter()
    trials = [] if from_file else closed_loop.run(
        config, headpose.arrays, networks, reach_model.arrays, settings.closed_loop_trials, jobs,
        lambda done, _total: progress(settings.repeats * len(inputs) + 1 + done, steps),
        {kind: _own_networks(config, headpose.arrays, kind) for kind in inputs[1:]})
    arrays.update(closed_loop.summarise(trials))
    loop_s = time.perf_counter() - began_loop
    metrics = _metrics(arrays, samples, protocols_s, loop_s)
    if len(inputs) > 1 or "accuracy_moved_seat" in arrays:
        metrics["by_input"] = {kind: _by_input(arrays, kind) for kind in inputs}
        # The RBFN's, flat as well: what a sweep's metrics: can name (evaluation.mixed_accuracy__ray).
        for kind, protocols in metrics["by_input"].items():
            for protocol, entry in protocols.items():
                if "rbfn" in entry:  # the head's too: on the samples every input reads, its own number
                    metrics[f"{protocol}_accuracy__{input_slug(kind)}"] = entry["rbfn"]["accuracy"]
    if from_file:
        for protocol in PROTOCOLS:
            metrics[f"{protocol}_accuracy_vs_attended"] = None
        metrics["source"], metrics["warnings"] = "file", skipped
    else:
        metrics["extraction_shortfall_deg_by_subject"] = _shortfall_deg(headpose.arrays)
    return arrays, metrics


def _own_networks(config: Config, arrays: dict[str, np.ndarray], kind: str) -> dict[str, RBFNetworkRegressor]:
    """Each caregiver's network for input ``kind``, by train-rbfn's procedure on her own set (the
    samples every input can read): the closed loop's networks beside train-rbfn's head ones."""
    samples = Samples.from_arrays(arrays, kind, common=True)
    rng = input_networks(config.run.seed, kind)
    return {name: train_on(samples, samples.own_rows(k), config.rbfn, rng).network
            for k, name in enumerate(samples.subject_names)}


def _mean(values: np.ndarray) -> float:
    return float(np.mean(values)) if len(values) else float("nan")  # no trials: no rate


def _median(values: np.ndarray) -> float:
    return float(np.median(values)) if len(values) else float("nan")


def _shortfall_deg(arrays: dict[str, np.ndarray]) -> dict[str, float]:
    """Per subject, the median angle (simulator truth, scoring only) by which the head at the
    extraction frame is short of where it comes to rest -- the farthest it turns from where it
    looked before the point. The closed loop reads her at rest; the networks learned poses
    taken at the extraction delay."""
    starts, times = arrays["frame_start"], arrays["times_s"]
    truth, shortfall = arrays["true_head_pose"], {}
    for k, name in enumerate(str(n) for n in arrays["subject_names"]):
        angles = []
        for row in np.flatnonzero((arrays["subject"] == k) & arrays["sample_valid"]):
            trace, clock = truth[starts[row]:starts[row + 1]], times[starts[row]:starts[row + 1]]
            before = trace[int(np.searchsorted(clock, arrays["start_s"][row]))]
            rest = trace[int(np.argmax(angle_deg(trace, np.tile(before, (len(trace), 1)))))]
            angles.append(float(angle_deg(truth[extraction_frame(arrays, row)], rest)[0]))
        shortfall[name] = float(np.median(angles)) if angles else float("nan")
    return shortfall


def _protocols(config: Config, samples: Samples, jobs: int, progress) -> dict[str, np.ndarray]:
    """Every protocol's accuracies over ``evaluate.repeats`` fresh splits; each repeat has its
    own generator, so repeats run in ``jobs`` processes with the same scores as in one."""
    repeats = config.evaluate.repeats
    scores: dict[str, list[np.ndarray]] = {}
    runs = Parallel(n_jobs=jobs, return_as="generator")(
        delayed(Leased(_repeat))(config, samples, r) for r in range(repeats))
    for r, one in enumerate(runs):
        for name, values in one.items():
            scores.setdefault(name, []).append(values)
        progress(r + 1)
    return {f"accuracy_{name}": np.array(values) for name, values in scores.items()}


def _repeat(config: Config, samples: Samples, r: int) -> dict[str, np.ndarray]:
    """One repeat of the three protocols: (methods, subjects[, subjects]) accuracies per protocol."""
    settings = config.evaluate
    subjects, methods = len(samples.subject_names), len(METHODS)
    scores = {}
    for scored in ("", "_vs_attended"):
        scores[f"same_subject{scored}"] = np.zeros((methods, subjects))
        scores[f"cross_subject{scored}"] = np.full((methods, subjects, subjects), np.nan)
        scores[f"mixed{scored}"] = np.zeros(methods)
    own = [samples.own_rows(k) for k in range(subjects)]
    moved = [samples.moved_seat_rows(k) for k in range(subjects)]
    if any(len(rows) for rows in moved):  # she sat elsewhere: her own network on those points
        for scored in ("", "_vs_attended"):
            scores[f"moved_seat{scored}"] = np.full((methods, subjects), np.nan)
    rng = evaluate_repeat(config.run.seed, r)
    for k in range(subjects):
        train, test = same_subject_split(samples, k, settings.same_subject_train,
                                         settings.same_subject_test, rng)
        for m, predict in enumerate(_classifiers(config, samples, train, rng)):
            _score(scores, "same_subject", (m, k), predict, samples, test)
            for other in range(subjects):
                if other != k:
                    _score(scores, "cross_subject", (m, k, other), predict, samples, own[other])
            if len(moved[k]):
                _score(scores, "moved_seat", (m, k), predict, samples, moved[k])
    train = mixed_training_rows(samples, config.rbfn.mixed_train_samples, rng)
    test = rng.choice(samples.mixed_test_rows(), size=len(samples.mixed_test_rows()))
    for m, predict in enumerate(_classifiers(config, samples, train, rng)):
        _score(scores, "mixed", (m,), predict, samples, test)
    return scores


def _classifiers(config: Config, samples: Samples, rows: np.ndarray, rng: np.random.Generator):
    """Row-indices -> toys, for the RBFN and each peer trained on ``rows``."""
    network = train_on(samples, rows, config.rbfn, rng).network
    yield lambda test: predict_toy(network, samples, test)
    for name in PEERS:
        peer = fit_peer(name, config.evaluate, samples.head_pose[rows], samples.label[rows],
                        int(rng.integers(2**31)))
        yield lambda test, peer=peer: peer.predict(samples.head_pose[test])


def _score(scores, protocol, index, predict, samples: Samples, rows: np.ndarray) -> None:
    toys = predict(rows)
    scores[protocol][index] = np.mean(toys == samples.label[rows])
    scores[f"{protocol}_vs_attended"][index] = np.mean(toys == samples.truth[rows])


def per_repeat(arrays: dict[str, np.ndarray], protocol: str, scored: str = "") -> np.ndarray:
    """(repeats, methods) accuracies of a protocol: subjects (pairs) averaged per repeat."""
    values = arrays[f"accuracy_{protocol}{scored}"]
    return np.nanmean(values.reshape(*values.shape[:2], -1), axis=2)


def _suffixed(name: str, kind: str) -> str:
    """An accuracy array's name for input ``kind``: ``accuracy_<protocol><suffix>[_vs_attended]``."""
    attended = "_vs_attended"
    if name.endswith(attended):
        return f"{name[:-len(attended)]}{input_suffix(kind)}{attended}"
    return f"{name}{input_suffix(kind)}"


def _by_input(arrays: dict[str, np.ndarray], kind: str) -> dict:
    """Each protocol's accuracy (RBFN, then each peer) with its central 95% over repeats, for one input."""
    summary = {}
    for protocol in (*PROTOCOLS, "moved_seat"):
        key = f"{protocol}{input_suffix(kind)}"
        if f"accuracy_{key}" not in arrays:
            continue
        accuracy = per_repeat(arrays, key)
        summary[protocol] = {}
        for m, method in enumerate(METHODS):
            low, high = percentile_interval(accuracy[:, m])
            summary[protocol][method] = {"accuracy": float(accuracy[:, m].mean()), "ci_low": low,
                                         "ci_high": high}
        summary[protocol]["rbfn_vs_attended"] = float(per_repeat(arrays, key, "_vs_attended")[:, 0].mean())
    if f"bayes{input_suffix(kind)}_mixed" in arrays:
        for noise, suffix in (("bayes", ""), ("bayes_tracker_error", "_tracker_error")):
            name = f"bayes{suffix}{input_suffix(kind)}"
            summary[noise] = {"same_subject": float(np.mean(arrays[f"{name}_same_subject"])),
                              "cross_subject": float(np.nanmean(arrays[f"{name}_cross_subject"])),
                              "mixed": float(arrays[f"{name}_mixed"])}
    selected = arrays.get(f"loop_selected{input_suffix(kind)}")
    if selected is not None and len(selected):
        # Where Nico could not read her eyes when her head settled, its head network answers (it
        # always has one): the closed loop as Nico would run it; and beside it, the trials it read.
        read = selected >= 0
        answered = np.where(read, selected, arrays["loop_selected"])
        hits = answered == arrays["loop_looked_at"]
        low, high = wilson_interval(int(hits.sum()), len(hits))
        read_hits = int(np.sum(selected[read] == arrays["loop_looked_at"][read]))
        read_low, read_high = wilson_interval(read_hits, int(read.sum()))
        on_read = read_hits / read.sum() if read.any() else float("nan")
        summary["closed_loop"] = {"rbfn": {"accuracy": float(hits.mean()), "ci_low": low, "ci_high": high},
                                  "read_rate": float(read.mean()),
                                  "read_trials": {"accuracy": float(on_read), "ci_low": read_low,
                                                  "ci_high": read_high}}
    return summary


def _metrics(arrays, samples: Samples, protocols_s: float, loop_s: float) -> dict:
    metrics: dict = {}
    def bayes(suffix: str) -> dict[str, float | None]:
        if f"bayes{suffix}_same_subject" not in arrays:  # samples from a file: no model behind them
            return dict.fromkeys(PROTOCOLS)
        return {"same_subject": float(np.mean(arrays[f"bayes{suffix}_same_subject"])),
                # One subject's optimal rule on another's poses, averaged over ordered pairs.
                "cross_subject": float(np.nanmean(arrays[f"bayes{suffix}_cross_subject"])),
                "mixed": float(arrays[f"bayes{suffix}_mixed"])}

    bound, tracker_error = bayes(""), bayes("_tracker_error")
    for protocol in PROTOCOLS:
        accuracy = per_repeat(arrays, protocol)
        low, high = percentile_interval(accuracy[:, 0])
        metrics[f"{protocol}_accuracy"] = float(accuracy[:, 0].mean())
        metrics[f"{protocol}_accuracy_ci_low"] = low
        metrics[f"{protocol}_accuracy_ci_high"] = high
        for m, name in enumerate(PEERS, start=1):
            metrics[f"{protocol}_accuracy_{name}"] = float(accuracy[:, m].mean())
            low, high = percentile_interval(accuracy[:, m])
            metrics[f"{protocol}_accuracy_{name}_ci_low"] = low
            metrics[f"{protocol}_accuracy_{name}_ci_high"] = high
        metrics[f"{protocol}_accuracy_bayes"] = bound[protocol]
        metrics[f"{protocol}_accuracy_bayes_tracker_error"] = tracker_error[protocol]
        attended = per_repeat(arrays, protocol, "_vs_attended")[:, 0]
        metrics[f"{protocol}_accuracy_vs_attended"] = float(attended.mean())
    names = samples.subject_names
    same = arrays["accuracy_same_subject"][:, 0].mean(axis=0)
    metrics["same_subject_accuracy_by_subject"] = {n: float(v) for n, v in zip(names, same, strict=True)}
    for key, name in (("bayes_by_subject", "bayes_same_subject"),
                      ("bayes_tracker_error_by_subject", "bayes_tracker_error_same_subject")):
        metrics[key] = ({n: float(v) for n, v in zip(names, arrays[name], strict=True)} if name in arrays
                        else dict.fromkeys(names))
    test = arrays["mixed_test_rows"]
    wrong = arrays["mixed_predicted_toy"] != samples.label[test]
    metrics["mixed_test_samples"] = int(len(test))
    metrics["mixed_misclassified"] = int(wrong.sum())
    looked, selected = arrays["loop_looked_at"], arrays["loop_selected"]
    success, settled = selected == looked, np.isfinite(arrays["loop_settle_s"])
    low, high = wilson_interval(int(success.sum()), len(success))
    metrics["closed_loop_trials"] = int(len(success))
    metrics["closed_loop_success_rate"] = _mean(success)
    metrics["closed_loop_success_ci_low"], metrics["closed_loop_success_ci_high"] = low, high
    mixed_success = arrays["loop_selected_mixed"] == looked
    metrics["closed_loop_success_rate_mixed_network"] = _mean(mixed_success)
    low, high = wilson_interval(int(mixed_success.sum()), len(mixed_success))
    metrics["closed_loop_success_mixed_ci_low"], metrics["closed_loop_success_mixed_ci_high"] = low, high
    metrics["closed_loop_unsettled_rate"] = _mean(selected < 0)
    metrics["closed_loop_pointing_success_rate"] = _mean(arrays["loop_pointed"] == looked)
    metrics["closed_loop_settle_s_median"] = _median(arrays["loop_settle_s"][settled])
    metrics["foveation_error_deg_median"] = _median(arrays["loop_foveation_deg"][settled])
    metrics["closed_loop_success_by_subject"] = {
        n: float(np.mean(success[arrays["loop_subject"] == k])) for k, n in enumerate(names)
        if np.any(arrays["loop_subject"] == k)}
    metrics["protocols_s"], metrics["closed_loop_s"] = protocols_s, loop_s
    return metrics
