"""The pipeline's stages, each declared once: the command line, sweeps and make's rules follow.

A ``Stage`` names its command, the module whose ``run`` computes it, the kind of artifact it
writes (``artifacts/kinds``: the config sections and upstream artifacts it is made with), its
own command-line options and the figures drawn from its outputs. ``jattn.cli`` makes a typer
command of each; ``jattn.make.rules`` writes ``stages.mk``, the Makefile's per-stage and
per-figure rules (``make registry``; a test checks it is current).

Adding a stage: a module in ``jattn/stages/`` (``run(config, <inputs>..., progress)`` returning
arrays and metrics), its config section in ``jattn/config/``, its artifact's ``Kind`` in
``artifacts/kinds.py`` and an entry in ``STAGES`` below; then ``make registry``.

Modules are named by dotted path and imported only when a stage runs, so that
``jattn --help`` needs none of numpy, PyBullet or OpenCV.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType
from typing import Any

from jattn.artifacts.kinds import (
    ACTIVE,
    BABBLE,
    EVALUATION,
    HEADPOSE,
    LEARNERS,
    LEARNERS_TUNING,
    POINTING,
    RBFN,
    REACH_CURVE,
    REACH_MODEL,
    Kind,
    Upstream,
)
from jattn.core.errors import InputError


@dataclass(frozen=True)
class Figure:
    """Files drawn from a stage's artifacts by ``draw(config, artifacts, run_dir)``."""

    draw: str  # "module:function"
    files: tuple[str, ...]  # under runs/<run>/ (for the Makefile)
    sections: tuple[str, ...] = ()  # config sections the drawing reads beyond the stage's
    after: tuple[Kind, ...] = ()  # later stages' artifacts it also reads where present: drawn again after them


@dataclass(frozen=True)
class Option:
    """A stage's own command-line option: its value becomes config overrides or a ``run`` keyword."""

    flag: str
    help: str
    kind: type = str
    repeatable: bool = False
    minimum: int | None = None
    overrides: Callable[[Any], list[str]] | None = None
    keyword: str | None = None
    parse: Callable[[Any], Any] = lambda value: value

    @property
    def name(self) -> str:
        return self.flag.lstrip("-").replace("-", "_")


@dataclass(frozen=True)
class Stage:
    """A ``jattn <command>``: the module whose ``run`` computes its artifact (``kinds``: what the
    artifact is made with and from), its own options and the figures drawn from it."""

    command: str
    help: str
    module: str | None  # has run(config, <upstream>..., progress); None: a stage that only draws
    kind: Kind | None  # the artifact it writes
    options: tuple[Option, ...] = ()
    figures: tuple[Figure, ...] = ()
    summary: tuple[str, ...] | None = None  # metrics shown after writing (None: all)
    afterword: str | None = None  # "module:function" (arrays) -> lines to print
    in_all: bool = True  # part of ``make all`` (else only its own make target)
    reads: tuple[str, ...] = ()  # a stage without an artifact: the config sections it reads

    def __post_init__(self) -> None:
        if (self.kind is None) == (not self.reads):
            raise ValueError(f"{self.command}: a stage has an artifact kind, or (drawing only) reads")
        if self.kind is not None and self.kind.writer != self.command:
            raise ValueError(f"{self.command}: writes {self.kind.name}, whose writer is {self.kind.writer}")

    def load(self) -> ModuleType:
        return importlib.import_module(self.module)

    @property
    def artifact(self) -> str | None:
        return self.kind.name if self.kind else None

    @property
    def sections(self) -> tuple[str, ...]:
        """The config sections it reads: its artifact's."""
        return self.kind.sections if self.kind else self.reads

    @property
    def inputs(self) -> tuple[Upstream, ...]:
        return self.kind.upstream if self.kind else ()

    @property
    def target(self) -> str:
        """What the Makefile builds for it: its artifact, else its first figure file."""
        return f"{self.artifact}.npz" if self.artifact else self.figures[0].files[0]


def _samples(value: int) -> list[str]:
    return [f"babble.samples={value}"]


def _point(text: str) -> tuple[float, float, float]:
    """``"x,y,z"`` -> three finite floats, or a bad-input error naming the flag."""
    parts = text.split(",")
    try:
        values = tuple(float(part) for part in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(value == value and abs(value) != float("inf") for value in values):
        raise InputError(f"--target {text!r}: expected three finite numbers X,Y,Z (m, robot frame)")
    return values


def _delay(text: str) -> list[str]:
    """``--delay 2.0`` / ``--delay learned`` as config overrides, refusing anything else."""
    if text.strip() == "learned":
        return ["collect.extraction=learned"]
    try:
        seconds = float(text)
    except ValueError:
        seconds = float("nan")
    if not (seconds >= 0 and seconds < 20):
        raise InputError(f"--delay {text!r}: expected seconds in [0, 20) or 'learned'")
    return ["collect.extraction=fixed", f"collect.extraction_delay_s={seconds}"]


def _names(text: str) -> list[str]:
    return [name.strip() for name in text.split(",") if name.strip()]


def _gui(wanted: bool) -> bool:
    """``--gui``: refused at once (before any work) where there is no display."""
    from jattn.world.bullet import require_display

    if wanted:
        require_display()
    return wanted


GUI = Option("--gui", "Show the world in PyBullet's window, in real time (needs a display).", bool,
             keyword="gui", parse=_gui)


STAGES: tuple[Stage, ...] = (
    Stage("babble", "Motor babbling: random arm poses, the hand located by stereo vision.",
          "jattn.stages.babble", BABBLE,
          options=(Option("--samples", "Babbling samples [default: babble.samples].", int, minimum=1,
                          overrides=_samples), GUI)),
    Stage("train-reach", "Learn the arm's forward model from babbling (network chosen by cross-validation).",
          "jattn.stages.train_reach", REACH_MODEL),
    Stage("point", "Reach for targets in reach, point at the toys and at targets beyond reach; Fig. 2.",
          "jattn.stages.point", POINTING,
          options=(Option("--target", "Also reach/point at X,Y,Z (m, robot frame; repeatable).",
                          repeatable=True, keyword="extra_targets",
                          parse=lambda texts: [_point(text) for text in texts]), GUI),
          figures=(Figure("jattn.figures.fig2:draw", ("figures/fig2.png",), ("render",)),),
          afterword="jattn.stages.point:describe_given"),
    Stage("reach-curve", "Forward-model and reaching error against the babbling budget (reach_curve.png).",
          "jattn.stages.reach_curve", REACH_CURVE,
          options=(Option("--jobs", "Babbling seeds in parallel processes (default: 2, or 1 on one core); "
                          "the same artifact whatever the number.", int, minimum=1, keyword="jobs"),),
          figures=(Figure("jattn.figures.reach_curve:draw", ("figures/reach_curve.png",)),)),
    Stage("collect-headpose", "Point for simulated caregivers, track their heads, measure the social "
          "delay; Figs 4-5.", "jattn.stages.collect_headpose", HEADPOSE,
          options=(Option("--delay", "Extract the head pose this many s after the arm stops, or "
                          "'learned' [default: collect.extraction_delay_s].", overrides=_delay),
                   Option("--subjects", "Comma-separated subject names [default: all of "
                          "caregiver.subjects].", keyword="only", parse=_names), GUI,
                   Option("--jobs", "Caregivers visited in parallel processes (default: 2, or 1 on one "
                          "core); the same artifact whatever the number.", int, minimum=1, keyword="jobs")),
          figures=(Figure("jattn.figures.social_delay:draw", ("figures/fig4.png", "figures/fig5.png")),)),
    Stage("train-rbfn", "Train the joint-attention networks (head pose -> toy), spread and goal by CV; "
          "Fig. 6.", "jattn.stages.train_rbfn", RBFN,
          figures=(Figure("jattn.figures.attention:draw_networks", ("figures/fig6.png",)),)),
    Stage("evaluate", "The paper's protocols with peers and the Bayes bound, the closed loop; Fig. 7, "
          "report.md.", "jattn.stages.evaluate", EVALUATION,
          options=(Option("--jobs", "Repeats and caregivers' closed loops in parallel processes (default: "
                          "2, or 1 on one core); the same artifact whatever the number.", int, minimum=1,
                          keyword="jobs"),),
          figures=(Figure("jattn.figures.attention:draw_evaluation", ("figures/fig7.png",)),
                   Figure("jattn.figures.inputs:draw", ("figures/inputs.png",)),
                   Figure("jattn.figures.report:draw", ("report.md",), after=(LEARNERS,))),
          summary=("same_subject_accuracy", "cross_subject_accuracy", "mixed_accuracy",
                   "same_subject_accuracy_bayes", "mixed_accuracy_bayes", "mixed_misclassified",
                   "closed_loop_success_rate")),
    Stage("tune-learners", "The same random search of every learner's unsourced parameters, on seeds "
          "the comparison does not report.", "jattn.stages.tune_learners", LEARNERS_TUNING,
          options=(Option("--jobs", "Candidates scored in parallel processes (default: 2, or 1 on one core); "
                          "the same artifact whatever the number.", int, minimum=1, keyword="jobs"),),
          summary=("score_default_active", "score_best_active", "score_default_passive", "score_best_passive",
                   "score_default_reinforcement", "score_best_reinforcement"),
          in_all=False),
    Stage("compare-learners", "The active, passive and reinforcement learners on one statistical world; "
          "Fig. 8.", "jattn.stages.compare_learners", LEARNERS,
          options=(Option("--jobs", "Seeds run in parallel processes (default: 2, or 1 on one core).", int,
                          minimum=1, keyword="jobs"),),
          figures=(Figure("jattn.figures.learners:draw", ("figures/fig8.png", "figures/fig8_control.png")),),
          summary=("auc_active_same", "auc_rl_same", "auc_passive_same", "auc_active_mixed", "auc_rl_mixed",
                   "auc_passive_mixed", "wall_s")),
    Stage("active", "Toy-choice policies against uniform and the stopping rule, on one statistical world "
          "per seed; active_curve.png.", "jattn.stages.active", ACTIVE,
          options=(Option("--jobs", "Seeds run in parallel processes (default: 2, or 1 on one core); the same "
                          "artifact whatever the number.", int, minimum=1, keyword="jobs"),),
          figures=(Figure("jattn.figures.active:draw", ("figures/active_curve.png",)),),
          summary=("uniform_same_at_budget", "uniform_mixed_at_budget", "point_s_mean",
                   "stop_samples_median_uniform", "stop_true_accuracy_median_uniform"),
          in_all=False),
    Stage("render", "PNGs of the scene: an observer's view, each of Nico's eyes, and Nico's preview.",
          None, None, reads=("run", "world", "render"),
          figures=(Figure("jattn.figures.scene:draw", ("figures/observer.png", "figures/left_eye.png",
                                                       "figures/right_eye.png", "figures/eyes_perceived.png",
                                                       "figures/nico_preview.png")),)),
)


def stage(command: str) -> Stage:
    return next(item for item in STAGES if item.command == command)


def producer(kind: Kind) -> Stage:
    """The stage that writes artifacts of ``kind``."""
    return stage(kind.writer)


def resolve(dotted: str) -> Callable[..., Any]:
    """``"module:function"`` -> the function."""
    module, _, name = dotted.partition(":")
    return getattr(importlib.import_module(module), name)
