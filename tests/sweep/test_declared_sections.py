"""Each stage reads only the config sections the registry declares for it (``Stage.sections``, and
``Figure.sections`` for what its figures read beyond them): the sections a sweep's key and the
Makefile's section stamps follow. A section read but not declared would let a sweep reuse, or
make skip, a stage whose output that section changed.

Each stage's ``run`` (and its figures' ``draw``) is called on the ci pipeline's artifacts with a
config that records the sections read from it. The stages run shrunk by overrides of their own
sizes (the same code paths, fewer samples, seeds and trials): the whole test takes about 40 s
beside the ci pipeline it shares.
"""

import dataclasses
import inspect

import numpy as np
import pytest
from threadpoolctl import threadpool_limits

from jattn.artifacts.store import Artifact
from jattn.config import Config, load_config
from jattn.core.progress import no_progress
from jattn.registry import STAGES, resolve
from tests.conftest import CI_CONFIG
from tests.stages.conftest import run_dir  # noqa: F401  (the shared ci pipeline, read only)

SECTIONS = {field.name for field in dataclasses.fields(Config)}

# Each stage at its smallest size that still runs every part of it.
SHRINK = {
    "babble": ["babble.samples=4"],
    "point": ["point.reachable_targets=1", "point.far_targets=1"],
    "reach-curve": ["curve.budgets=[10]", "curve.reach_targets=1"],
    "collect-headpose": ["collect.samples_per_subject=2", "collect.mixed_test_samples=0"],
    "evaluate": ["evaluate.repeats=1", "evaluate.bayes_draws=10", "evaluate.bayes_test_poses=10",
                 "evaluate.closed_loop_trials=1"],
    **{command: ["collect.calibration_frames=20", "learners.seeds=[0]", "learners.caregivers=1",
                 "learners.test_trials_per_subject=2", "learners.active_checkpoints=[2]",
                 "learners.active_same_checkpoints=[2]", "learners.passive_checkpoints=[1]",
                 "learners.passive_same_checkpoints=[1]", "learners.reinforcement_checkpoints=[1]",
                 "learners.reinforcement_same_checkpoints=[1]", "learners.reinforcement_session_steps=1",
                 "tuning.seeds=[1000]", "tuning.candidates_per_round=1", "tuning.rounds=1"]
       for command in ("tune-learners", "compare-learners")},
    "active": ["active.seeds=[0]", "active.budget=4", "active.checkpoints=[2, 4]",
               "active.test_trials_per_subject=1"],
}

# Sections a stage (or its figures) reads without using them, and the keys it reads there:
# ``Robot(scene, config.point)`` takes the arm's rest pose and the eyes' pitch for reaching (``point``)
# when it is made, also in the stages and drawings that never reach. Each is checked to be unused:
# the output is the same with those keys changed.
_ROBOT = {"point": {"start_deg": "[0.0, 0.0, 0.0, 30.0, 0.0, 0.0]", "eye_pitch_deg": "-5.0"}}
UNUSED = {"babble": _ROBOT, "train-reach": _ROBOT, "render": _ROBOT}


class _Keys:
    """A config section that records the keys read from it."""

    def __init__(self, section, keys: set[str]):
        self._section, self._keys = section, keys

    def __getattr__(self, name):
        self._keys.add(name)
        return getattr(self._section, name)


class Recording:
    """A ``Config`` that records the sections read from it (and, for ``keys``'s sections, which
    of their keys)."""

    def __init__(self, config: Config, keys: dict[str, set[str]] | None = None):
        self._config, self.read, self.keys = config, set(), keys or {}

    def __getattr__(self, name):
        value = getattr(self._config, name)
        if name in SECTIONS:
            self.read.add(name)
            if name in self.keys:
                return _Keys(value, self.keys[name])
        return value

    def section(self, *names: str) -> dict:
        self.read.update(names)
        return self._config.section(*names)


def _config(command: str, extra: list[str] = ()) -> Config:
    return load_config(CI_CONFIG, overrides=[*SHRINK.get(command, []), *extra])


def _run(item, config, pipeline) -> tuple[dict, dict]:
    """The stage's ``run`` on ``pipeline``'s artifacts, in this process (one BLAS thread, as
    ``jattn`` runs it), with its own options at their smallest."""
    module = item.load()
    inputs = {inp.kind.name: inp.kind.load(pipeline) for inp in item.inputs if inp.to_run}
    parameters = inspect.signature(module.run).parameters
    options = {"jobs": 1} if "jobs" in parameters else {}
    if "only" in parameters:  # one caregiver
        options["only"] = [next(iter(_config(item.command).caregiver.subjects))]
    with threadpool_limits(limits=1):
        return module.run(config, **inputs, **options, progress=no_progress)


def _same(arrays: dict, other: dict) -> bool:
    return arrays.keys() == other.keys() and all(
        np.array_equal(arrays[k], other[k], equal_nan=arrays[k].dtype.kind == "f") for k in arrays)


@pytest.mark.parametrize("item", [item for item in STAGES if item.module], ids=lambda item: item.command)
def test_a_stage_reads_only_the_config_sections_it_declares(item, run_dir, tmp_path):  # noqa: F811
    config = _recording(item.command)
    arrays, metrics = _run(item, config, run_dir)
    _within(item.command, config, set(item.sections), lambda changed: _run(item, changed, run_dir)[0],
            arrays, _same)
    # Its figures read only the stage's sections and their own: drawn from the pipeline's
    # artifact where it has one, else from this one.
    own = None
    if item.artifact:
        own = (item.kind.load(run_dir)
               if (run_dir / f"{item.artifact}.npz").is_file() else Artifact(arrays, {"metrics": metrics}))
    _draws_within(item, run_dir, own, tmp_path)


def test_a_stage_that_only_draws_reads_only_its_sections(run_dir, tmp_path):  # noqa: F811
    for item in STAGES:
        if not item.module:
            _draws_within(item, run_dir, None, tmp_path / item.command)


def _recording(command: str) -> "Recording":
    return Recording(_config(command), {section: set() for section in UNUSED.get(command, {})})


def _within(command: str, config: "Recording", declared: set[str], again, output, same) -> None:
    """``config`` was read only in ``declared``, or in ``UNUSED`` sections at their listed keys,
    which do not change the output: ``again(config with them changed)`` is ``same`` as ``output``."""
    undeclared = config.read - declared
    assert undeclared <= set(UNUSED.get(command, {})), (
        f"{command} reads {sorted(undeclared)}: add them to its kind's sections (jattn/artifacts/kinds.py)")
    for section in undeclared:
        perturbed = UNUSED[command][section]
        read = config.keys[section]
        assert read <= set(perturbed), f"{command} reads {section}.{sorted(read)}: declare {section}"
        changed = _config(command, [f"{section}.{key}={value}" for key, value in perturbed.items()])
        assert changed != _config(command)
        assert same(again(changed), output), f"{command}'s output depends on {section}"


def _draws_within(item, pipeline, own, tmp_path) -> None:
    """Draw the stage's figures into ``tmp_path``, from ``pipeline``'s artifacts and ``own``; each
    reads only the stage's sections and its own."""
    artifacts = {inp.kind.name: inp.kind.load(pipeline) if (pipeline / f"{inp.kind.name}.npz").is_file()
                 else None for inp in item.inputs}
    if item.artifact:
        artifacts[item.artifact] = own
    for k, figure in enumerate(item.figures):
        config = _recording(item.command)
        drawn = _draw(figure, config, artifacts, tmp_path / f"{k}")
        def again(changed, figure=figure, k=k):
            return _draw(figure, changed, artifacts, tmp_path / f"{k}-changed")

        _within(item.command, config, {*item.sections, *figure.sections}, again, drawn,
                lambda one, other: one == other)


def _draw(figure, config, artifacts, where) -> list[bytes]:
    """The figure's files drawn into ``where``/runs/ci, as bytes."""
    folder = where / "runs" / "ci"
    folder.mkdir(parents=True, exist_ok=True)
    return [path.read_bytes() for path in resolve(figure.draw)(config, artifacts, folder)]


def test_the_recording_config_sees_what_is_read():
    config = Recording(load_config(CI_CONFIG), {"point": set()})
    assert config.babble.samples == 40 and config.point.far_targets == 2 and config.section("world", "run")
    assert config.read == {"babble", "point", "world", "run"} and config.keys == {"point": {"far_targets"}}
