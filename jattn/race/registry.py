"""The race's learners, one entry each, under one name: the stages, the tuning search, the
figures and the Gymnasium environment find them here.

Adding a learner: a module in ``race/learners/`` with ``make(lane, parameters, **options)``
returning a ``Learner`` (``race/learner``), and an ``Entry`` below. Its curves then appear in the
``learners`` artifact under its key, with its checkpoints
``learners.<name>_checkpoints``/``<name>_same_checkpoints`` and its overrides ``learners.<name>``.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from jattn.config import Config
from jattn.core.errors import InputError
from jattn.learning.active import ActiveParameters
from jattn.learning.bandit import BanditParameters
from jattn.learning.passive import PassiveParameters
from jattn.learning.reinforcement import ReinforcementParameters
from jattn.race.learner import EVENTS, FRAMES, POINTS, Entry, Run
from jattn.race.learners import active, bandit, passive, reinforcement

LEARNERS: tuple[Entry, ...] = (
    Entry("active", ActiveParameters, active.make, POINTS),
    # Nagai's condition, toys placed anew every event; and -- mixed only, a control -- where they
    # are (no pairing of her pose with a toy is then more frequent than another: learning/passive).
    Entry("passive", PassiveParameters, passive.make, EVENTS,
          runs=(Run("passive", {"layout": "moving"}),
                Run("passive_fixed", {"layout": "fixed"}, ("mixed",), baseline=False))),
    # "rl": its name in the learners artifact since the first race (renaming it changes the bytes).
    Entry("reinforcement", ReinforcementParameters, reinforcement.make, FRAMES, key="rl",
          configure=lambda config: {"algorithm": config.learners.reinforcement_algorithm}),
    # LinUCB over the same pose cells, in the same sessions with the same reward: the environment's
    # constants (her frames, rewards, habituation) are the reinforcement learner's -- its module's,
    # as learners.reinforcement sets them (the tuning searches none of them, so not tuned.*).
    Entry("bandit", BanditParameters, bandit.make, FRAMES, checkpoints_of="reinforcement",
          configure=lambda config: {"environment": parameters(
              entry("reinforcement"), config.learners.reinforcement, config, "learners.reinforcement")}),
)
REFERENCE = "active"  # the learner the others' factors are measured against (the paper's)


def entry(name: str) -> Entry:
    """The learner named ``name``."""
    for item in LEARNERS:
        if item.name == name:
            return item
    raise KeyError(f"no learner {name!r} (one of {', '.join(item.name for item in LEARNERS)})")


def runs() -> list[tuple[Entry, Run]]:
    """Every (learner, condition) raced, in the registry's order."""
    return [(item, run) for item in LEARNERS for run in item.raced]


def of_run(key: str) -> Entry:
    """The learner whose curves the ``learners`` artifact names ``key`` (a run's key)."""
    for item, run in runs():
        if run.key == key:
            return item
    raise KeyError(f"no raced curve {key!r} (one of {', '.join(run.key for _, run in runs())})")


def parameters(item: Entry, values: dict[str, Any], config: Config, where: str) -> Any:
    """A learner's parameters from ``values`` over its module's defaults (and what the config sets,
    ``configure``); an ``InputError`` naming ``where`` for an unknown name or a value out of range."""
    # YAML numbers come as floats: a count given as 20.0 is 20.
    counts = {f.name for f in dataclasses.fields(item.parameters) if f.type == "int"}
    values = {name: int(value) if name in counts and float(value).is_integer() else value
              for name, value in values.items()}
    try:
        return item.parameters(**values, **(item.configure(config) if item.configure else {}))
    except (TypeError, ValueError) as exc:
        raise InputError(f"{where}: {exc}") from None


def chosen(config: Config) -> dict[str, Any]:
    """Every learner's parameters: its module's defaults, overridden by the tuning's winners
    (``tuned.<name>``, data/learners_tuned.yaml), those by ``learners.<name>``."""
    return {item.name: chosen_one(config, item.name) for item in LEARNERS}


def chosen_one(config: Config, name: str) -> Any:
    """One learner's parameters, as ``chosen`` gives them."""
    item = entry(name)
    tuned, own = getattr(config.tuned, name, {}), getattr(config.learners, name, {})
    # Blamed on the section a bad value comes from: the config's own overrides, or the tuning's file.
    parameters(item, tuned, config, f"tuned.{name} (data/learners_tuned.yaml: rerun make tune-learners)")
    return parameters(item, {**tuned, **own}, config, f"learners.{name}")


def checkpoints(config: Config, item: Entry, setting: str) -> tuple[int, ...]:
    """A learner's checkpoints in a setting (experience: all caregivers' in mixed, hers in same)."""
    name = item.checkpoints_of or item.name
    return getattr(config.learners, f"{name}_checkpoints" if setting == "mixed" else f"{name}_same_checkpoints")
