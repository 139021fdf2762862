"""Every kind of artifact, declared once: its name, schema version, the command that writes it,
the config sections it is made with and the upstream kinds it is made from.

The stage registry, the command line, running a stage, sweeps, make's rules and the Gymnasium
environments all read these declarations (``HEADPOSE.load(run_dir, config)``), never a stage's
module: an artifact is a file format, and who may read it does not depend on whose code wrote
it. A schema's major version changes when its arrays change meaning; a reader refuses another
major with the command to rerun (``docs/artifacts.md``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from jattn.artifacts.store import Artifact


class Sections(Protocol):
    """A config, as far as an artifact sees it: its sections as plain mappings."""

    def section(self, *names: str) -> dict[str, Any]: ...


@dataclass(frozen=True)
class Upstream:
    """An artifact kind another is made from."""

    kind: Kind
    match: tuple[str, ...] = ("world",)  # config sections that must equal those it was made with
    to_run: bool = True  # handed to the stage's ``run``; else loaded only to check it (and for figures)
    required: bool = True  # else absent is None (the stage says when it needs it)


@dataclass(frozen=True)
class Kind:
    """One kind of artifact: ``<run>/<name>.npz`` with its ``<name>.yaml`` header."""

    name: str
    version: int  # the schema's major version
    writer: str  # the command that writes it (named in every "rerun" message)
    sections: tuple[str, ...]  # the config sections it is made with (its header records them)
    upstream: tuple[Upstream, ...] = ()

    @property
    def schema(self) -> str:
        return f"jattn.{self.name}/{self.version}"

    @property
    def rerun(self) -> str:
        return f"jattn {self.writer}"

    def load(self, run_dir: Path, config: Sections | None = None, sections: tuple[str, ...] | None = None,
             name: str | None = None) -> Artifact:
        """The artifact in ``run_dir``, checked (``load_artifact``): with ``config``, current for
        it -- made with the same ``sections`` (default: all of its own). ``name``: a file of this
        kind under another name (a copy beside it)."""
        from jattn.artifacts.store import load_artifact  # numpy: only once an artifact is read

        wanted = config.section(*(self.sections if sections is None else sections)) if config else None
        return load_artifact(run_dir, name or self.name, self.schema, wanted, rerun=self.rerun)


BABBLE = Kind("babble", 1, "babble", ("run", "world", "babble"))
REACH_MODEL = Kind("reach_model", 1, "train-reach", ("run", "world", "babble", "forward_model"),
                   (Upstream(BABBLE),))
POINTING = Kind("pointing", 1, "point", ("run", "world", "point"), (Upstream(REACH_MODEL),))
REACH_CURVE = Kind("reach_curve", 1, "reach-curve",
                   ("run", "world", "babble", "forward_model", "point", "curve"))
# 3: latencies, not delays, per subject; per-episode toy records and head turns.
# 4: the eyes section: her gaze read (eyes.read) and the moved-seat set (split 2).
HEADPOSE = Kind("headpose", 4, "collect-headpose", ("run", "world", "point", "caregiver", "collect", "eyes"),
                (Upstream(POINTING, to_run=False), Upstream(REACH_MODEL)))
RBFN = Kind("rbfn", 1, "train-rbfn", ("run", "rbfn"), (Upstream(HEADPOSE),))
# 2: the closed loop read by the mixed network too. 3: every protocol per network input, moved seat.
EVALUATION = Kind(
    "evaluation", 3, "evaluate",
    # collect: the closed loop's Nico finds each caregiver's face as collection does.
    ("run", "world", "point", "caregiver", "collect", "eyes", "rbfn", "evaluate"),
    # The Bayes bound and the closed loop re-enact the caregivers: with the model the data came
    # from, or not at all. The protocols retrain with the networks' own procedure. Samples
    # imported from a file (import-headpose) have no simulated Nico behind them.
    (Upstream(HEADPOSE, ("world", "caregiver", "eyes")), Upstream(RBFN, ("rbfn",)),
     Upstream(REACH_MODEL, required=False), Upstream(POINTING, to_run=False, required=False),
     Upstream(BABBLE, to_run=False, required=False)))
# The learners' worlds: every section that makes Nico, her people and their tracking.
_LEARNER_WORLD = ("run", "world", "point", "caregiver", "collect", "rbfn")
# 3: rounds, both settings, every learner the same trials.
LEARNERS_TUNING = Kind("learners_tuning", 3, "tune-learners", (*_LEARNER_WORLD, "babble", "learners", "tuning"),
                       (Upstream(REACH_MODEL),))
# 3: the bandit; crossings as censored data (Kaplan-Meier), the tuning's winners (``tuned``).
LEARNERS = Kind("learners", 3, "compare-learners", (*_LEARNER_WORLD, "babble", "learners", "tuned"),
                (Upstream(REACH_MODEL),))
# 2: crossings of fixed levels per seed, point_s.
ACTIVE = Kind("active", 2, "active", (*_LEARNER_WORLD, "active"), (Upstream(REACH_MODEL),))

# Not a stage's: ``jattn calibrate`` writes it beside its design points (runs/<calibration>/), from
# its calibration file, which its header records as its one section.
CALIBRATION = Kind("calibration", 1, "calibrate", ("calibration",))

KINDS: dict[str, Kind] = {kind.name: kind for kind in (
    BABBLE, REACH_MODEL, POINTING, REACH_CURVE, HEADPOSE, RBFN, EVALUATION, LEARNERS_TUNING, LEARNERS, ACTIVE)}


def kind(name: str) -> Kind:
    """The kind named ``name``."""
    return KINDS[name]
