"""The environments' arguments, as small dataclasses checked in one place -- each field by what its
metadata says it may be -- before anything is loaded or rendered. A bad one is a ``ValueError``
of one sentence naming it (what Gymnasium users expect of ``gymnasium.make``)."""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from jattn.config import Config

PERCEPTIONS = ("statistical", "rendered")
RENDER_MODES = ("rgb_array",)
SETTINGS = ("mixed", "same")
_PEOPLE = re.compile(r"(named|population)(?::([1-9][0-9]*))?")


def _choice(default: Any, choices: tuple, optional: bool = False) -> Any:
    return field(default=default, metadata={"choices": choices, "optional": optional})


def _count(default: int | None, minimum: int) -> Any:
    """A whole number >= ``minimum`` (None: the race's own)."""
    return field(default=default, metadata={"count": minimum})


def _number(default: float | None = None, minimum: float | None = None) -> Any:
    """A finite number (>= ``minimum`` where given; None: the race's own)."""
    return field(default=default, metadata={"number": minimum})


@dataclass(frozen=True)
class Options:
    """What both environments are made from.

    ``config``: a config file (with ``overrides``, dotted.key=value) or a ``Config`` [default:
    the project's configs/default.yaml]; ``reach_model``: Nico's forward model, its npz or a run
    folder holding it [default: ``runs/<run.name>/``]; ``people``: 'named' (the config's
    subjects), 'population' (``learners.caregivers`` drawn per seed) or 'population:N';
    ``toys``: the first N toys; ``perception``: 'statistical' (her tracker model) or 'rendered'.
    """

    config: str | Path | Config | None = None
    overrides: tuple[str, ...] = ()
    reach_model: str | Path | None = None
    people: str = "named"
    toys: int | None = None  # checked against the world's toys once the config is read
    perception: str = _choice("statistical", PERCEPTIONS)
    render_mode: str | None = _choice(None, RENDER_MODES, optional=True)

    def __post_init__(self) -> None:
        for spec in dataclasses.fields(self):
            _check(spec, getattr(self, spec.name))
        self.people_mode()

    def people_mode(self) -> tuple[str, int | None]:
        """``people`` as ("named" or "population", the number drawn per seed or None)."""
        match = _PEOPLE.fullmatch(self.people) if isinstance(self.people, str) else None
        if match is None:
            raise ValueError(f"people={self.people!r}: expected 'named', 'population' or 'population:N' "
                             "(N >= 1 caregivers drawn per seed)")
        return match.group(1), int(match.group(2)) if match.group(2) else None


@dataclass(frozen=True)
class GazeFollowingOptions(Options):
    """``GazeFollowing-v0``'s: every one left None is the learner race's (``learners`` section and
    ``learning.reinforcement.ReinforcementParameters`` with the section's overrides)."""

    people: str = "population"
    setting: str = _choice("mixed", SETTINGS)
    subject: int = _count(0, 0)  # her index, with setting 'same'
    session_steps: int | None = _count(None, 1)
    pause_s: float | None = _number(minimum=0)
    p_valid: float | None = _number()
    reward_interesting_toy: float | None = _number()
    reward_other_toy: float | None = _number()
    reward_face: float | None = _number()
    habituation_time_steps: float | None = _number(minimum=1)
    recovery_time_steps: float | None = _number(minimum=1)

    # The reinforcement learner's parameters an argument may set.
    PARAMETERS = ("p_valid", "reward_interesting_toy", "reward_other_toy", "reward_face",
                  "habituation_time_steps", "recovery_time_steps")

    def parameters(self) -> dict[str, float]:
        """The reinforcement parameters these options set (the others: the race's)."""
        return {name: getattr(self, name) for name in self.PARAMETERS if getattr(self, name) is not None}


@dataclass(frozen=True)
class PointAndReadOptions(Options):
    """``PointAndRead-v0``'s: ``budget`` points per caregiver [default: ``active.budget``]."""

    budget: int | None = _count(None, 1)


def _check(spec: dataclasses.Field, value: Any) -> None:
    """``value`` against what ``spec``'s metadata allows; a ``ValueError`` naming it if not."""
    name, rules = spec.name, spec.metadata
    if "choices" in rules and not (value is None and rules["optional"]) and value not in rules["choices"]:
        raise ValueError(f"{name}={value!r}: expected one of {', '.join(map(repr, rules['choices']))}")
    if value is None:
        return
    if "count" in rules and (isinstance(value, bool) or not isinstance(value, int) or value < rules["count"]):
        raise ValueError(f"{name}={value!r}: expected a whole number >= {rules['count']}")
    if "number" in rules:
        least = rules["number"]
        real = not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
        if not real or (least is not None and value < least):
            bound = f" >= {least}" if least is not None else ""
            raise ValueError(f"{name}={value!r}: expected a finite number{bound}")
