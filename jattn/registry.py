"""The pipeline's stages, each declared once: the CLI, the artifact map and the Makefile follow.

A ``Stage`` names its command, the module that computes it (``SCHEMA`` and ``run``),
the artifact it writes, the config sections it reads, the upstream artifacts it
loads (and which of their config sections must match), its extra command-line
options and the figures drawn from its outputs. ``jattn.cli`` makes a typer command
of each; ``python -m jattn.registry makefile`` writes ``stages.mk``, the Makefile's
per-stage and per-figure rules, each depending on the code files it runs (``jattn.imports``
reads them from the imports); a test checks it is current.

Adding a stage: a module in ``jattn/stages/`` (``SCHEMA``, ``run(config, <inputs>...,
progress)`` returning arrays and metrics), its config section in ``config.py``, and an
entry in ``STAGES`` below; then ``make registry`` (rewrites ``stages.mk``).

Modules are named by dotted path and imported only when a stage runs, so that
``jattn --help`` needs none of numpy, PyBullet or OpenCV.
"""

from __future__ import annotations

import dataclasses
import importlib
import sys
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType
from typing import Any

from jattn.core.errors import InputError


@dataclass(frozen=True)
class Input:
    """An upstream artifact a stage loads."""

    artifact: str
    match: tuple[str, ...] = ("world",)  # config sections that must equal those it was made with
    to_run: bool = True  # passed to ``run``; else loaded to check it (and for the figures)
    required: bool = True  # else absent is None (the stage says when it needs it)


@dataclass(frozen=True)
class Figure:
    """Files drawn from a stage's artifacts by ``draw(config, artifacts, run_dir)``."""

    draw: str  # "module:function"
    files: tuple[str, ...]  # under runs/<run>/ (for the Makefile)
    sections: tuple[str, ...] = ()  # config sections the drawing reads beyond the stage's
    after: tuple[str, ...] = ()  # artifacts of later stages it also reads where present: drawn again after them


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
    command: str
    help: str
    module: str | None  # has SCHEMA and run(); None: a stage that only draws
    artifact: str | None
    sections: tuple[str, ...]
    inputs: tuple[Input, ...] = ()
    options: tuple[Option, ...] = ()
    figures: tuple[Figure, ...] = ()
    summary: tuple[str, ...] | None = None  # metrics shown after writing (None: all)
    afterword: str | None = None  # "module:function" (arrays) -> lines to print
    in_all: bool = True  # part of ``make all`` (else only its own make target)

    def load(self) -> ModuleType:
        return importlib.import_module(self.module)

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
          "jattn.stages.babble", "babble", ("run", "world", "babble"),
          options=(Option("--samples", "Babbling samples [default: babble.samples].", int, minimum=1,
                          overrides=_samples), GUI)),
    Stage("train-reach", "Learn the arm's forward model from babbling (network chosen by cross-validation).",
          "jattn.stages.train_reach", "reach_model", ("run", "world", "babble", "forward_model"),
          inputs=(Input("babble"),)),
    Stage("point", "Reach for targets in reach, point at the toys and at targets beyond reach; Fig. 2.",
          "jattn.stages.point", "pointing", ("run", "world", "point"),
          inputs=(Input("reach_model"),),
          options=(Option("--target", "Also reach/point at X,Y,Z (m, robot frame; repeatable).",
                          repeatable=True, keyword="extra_targets",
                          parse=lambda texts: [_point(text) for text in texts]), GUI),
          figures=(Figure("jattn.figures.fig2:draw", ("figures/fig2.png",), ("render",)),),
          afterword="jattn.stages.point:describe_given"),
    Stage("reach-curve", "Forward-model and reaching error against the babbling budget (reach_curve.png).",
          "jattn.stages.reach_curve", "reach_curve",
          ("run", "world", "babble", "forward_model", "point", "curve"),
          options=(Option("--jobs", "Babbling seeds in parallel processes (default: 2, or 1 on one core); "
                          "the same artifact whatever the number.", int, minimum=1, keyword="jobs"),),
          figures=(Figure("jattn.figures.reach_curve:draw", ("figures/reach_curve.png",)),)),
    Stage("collect-headpose", "Point for simulated caregivers, track their heads, measure the social "
          "delay; Figs 4-5.", "jattn.stages.collect_headpose", "headpose",
          ("run", "world", "point", "caregiver", "collect"),
          inputs=(Input("pointing", to_run=False), Input("reach_model")),
          options=(Option("--delay", "Extract the head pose this many s after the arm stops, or "
                          "'learned' [default: collect.extraction_delay_s].", overrides=_delay),
                   Option("--subjects", "Comma-separated subject names [default: all of "
                          "caregiver.subjects].", keyword="only", parse=_names), GUI,
                   Option("--jobs", "Caregivers visited in parallel processes (default: 2, or 1 on one "
                          "core); the same artifact whatever the number.", int, minimum=1, keyword="jobs")),
          figures=(Figure("jattn.figures.social_delay:draw", ("figures/fig4.png", "figures/fig5.png")),)),
    Stage("train-rbfn", "Train the joint-attention networks (head pose -> toy), spread and goal by CV; "
          "Fig. 6.", "jattn.stages.train_rbfn", "rbfn", ("run", "rbfn"),
          inputs=(Input("headpose"),),
          figures=(Figure("jattn.figures.attention:draw_networks", ("figures/fig6.png",)),)),
    Stage("evaluate", "The paper's protocols with peers and the Bayes bound, the closed loop; Fig. 7, "
          "report.md.", "jattn.stages.evaluate", "evaluation",
          # collect: the closed loop's Nico finds each caregiver's face as collection does.
          ("run", "world", "point", "caregiver", "collect", "rbfn", "evaluate"),
          # The Bayes bound and the closed loop re-enact the caregivers: with the model the data
          # came from, or not at all. The protocols retrain with the networks' own procedure.
          # Samples imported from a file (import-headpose) have no simulated Nico behind them.
          inputs=(Input("headpose", ("world", "caregiver")), Input("rbfn", ("rbfn",)),
                  Input("reach_model", required=False), Input("pointing", to_run=False, required=False),
                  Input("babble", to_run=False, required=False)),
          options=(Option("--jobs", "Repeats and caregivers' closed loops in parallel processes (default: "
                          "2, or 1 on one core); the same artifact whatever the number.", int, minimum=1,
                          keyword="jobs"),),
          figures=(Figure("jattn.figures.attention:draw_evaluation", ("figures/fig7.png",)),
                   Figure("jattn.figures.report:draw", ("report.md",), after=("learners",))),
          summary=("same_subject_accuracy", "cross_subject_accuracy", "mixed_accuracy",
                   "same_subject_accuracy_bayes", "mixed_accuracy_bayes", "mixed_misclassified",
                   "closed_loop_success_rate")),
    Stage("tune-learners", "The same random search of every learner's unsourced parameters, on seeds "
          "the comparison does not report.", "jattn.stages.tune_learners", "learners_tuning",
          ("run", "world", "point", "caregiver", "collect", "rbfn", "babble", "learners", "tuning"),
          inputs=(Input("reach_model"),),
          options=(Option("--jobs", "Candidates scored in parallel processes (default: 2, or 1 on one core); "
                          "the same artifact whatever the number.", int, minimum=1, keyword="jobs"),),
          summary=("score_default_active", "score_best_active", "score_default_passive", "score_best_passive",
                   "score_default_reinforcement", "score_best_reinforcement"),
          in_all=False),
    Stage("compare-learners", "The active, passive and reinforcement learners on one statistical world; "
          "Fig. 8.", "jattn.stages.compare_learners", "learners",
          ("run", "world", "point", "caregiver", "collect", "rbfn", "babble", "learners"),
          inputs=(Input("reach_model"),),
          options=(Option("--jobs", "Seeds run in parallel processes (default: 2, or 1 on one core).", int,
                          minimum=1, keyword="jobs"),),
          figures=(Figure("jattn.figures.learners:draw", ("figures/fig8.png", "figures/fig8_control.png")),),
          summary=("auc_active_same", "auc_rl_same", "auc_passive_same", "auc_active_mixed", "auc_rl_mixed",
                   "auc_passive_mixed", "wall_s")),
    Stage("active", "Toy-choice policies against uniform and the stopping rule, on one statistical world "
          "per seed; active_curve.png.", "jattn.stages.active", "active",
          ("run", "world", "point", "caregiver", "collect", "rbfn", "active"),
          inputs=(Input("reach_model"),),
          options=(Option("--jobs", "Seeds run in parallel processes (default: 2, or 1 on one core); the same "
                          "artifact whatever the number.", int, minimum=1, keyword="jobs"),),
          figures=(Figure("jattn.figures.active:draw", ("figures/active_curve.png",)),),
          summary=("uniform_same_at_budget", "uniform_mixed_at_budget", "point_s_mean",
                   "stop_samples_median_uniform", "stop_true_accuracy_median_uniform"),
          in_all=False),
    Stage("render", "PNGs of the scene: an observer's view, each of Nico's eyes, and Nico's preview.",
          None, None, ("run", "world", "render"),
          figures=(Figure("jattn.figures.scene:draw", ("figures/observer.png", "figures/left_eye.png",
                                                       "figures/right_eye.png", "figures/eyes_perceived.png",
                                                       "figures/nico_preview.png")),)),
)


def stage(command: str) -> Stage:
    return next(item for item in STAGES if item.command == command)


def producer(artifact: str) -> Stage:
    """The stage that writes ``artifact``."""
    return next(item for item in STAGES if item.artifact == artifact)


def resolve(dotted: str) -> Callable[..., Any]:
    """``"module:function"`` -> the function."""
    module, _, name = dotted.partition(":")
    return getattr(importlib.import_module(module), name)


# What every recipe runs: the ``jattn`` console script (``[project.scripts]`` in pyproject.toml),
# which dispatches to the stage's command; a redraw rule's recipe is its ``draw`` command.
CLI = "jattn.cli:main"
DRAW = "jattn.cli:draw"


def sources(item: Stage, redraw: bool = False) -> tuple[str, ...]:
    """Where the code a rule of ``item`` runs starts, for ``jattn.imports``: the CLI and the
    stage's module, or -- for its redraw rule -- its figures' ``draw`` functions; both import the
    upstream stages' modules (for their ``SCHEMA``), a redraw the stage's own too."""
    upstream = [f"{producer(inp.artifact).module}:SCHEMA" for inp in item.inputs]
    drawn = [figure.draw for figure in item.figures]
    if redraw:
        return (CLI, DRAW, f"{item.module}:SCHEMA", *upstream, *drawn)
    if not item.module:  # a stage that only draws: its rule is its figures'
        return (CLI, *upstream, *drawn)
    # Its recipe draws the figures too, but their code cannot change the artifact: the redraw
    # rule, downstream of it, depends on that code and draws them again.
    return (CLI, item.module, *upstream, *([item.afterword] if item.afterword else []))


def _variable(name: str, words: list[str], width: int = 110) -> list[str]:
    """``name := words``, wrapped with backslash-newlines (which make reads as spaces)."""
    lines, line = [], f"{name} :="
    for word in words:
        if len(line) + 1 + len(word) > width - 2:
            lines.append(f"{line} \\")
            line = " "
        line += f" {word}"
    return [*lines, line]


def makefile() -> str:
    """``stages.mk``: a rule per stage, a redraw rule per stage's figures (so that editing their
    code, or a config section only they read, draws them again without rerunning the stage), and
    the variables the Makefile builds ``all`` from. Each rule depends on the files of the code it
    runs and the ``data/`` files that code reads (``jattn.imports``), not on the whole package."""
    from jattn.config import Config  # not at import: ``jattn --help`` needs no config
    from jattn.imports import ROOT, Imports

    names = [field.name for field in dataclasses.fields(Config)]
    graph = Imports()

    def files(roots: tuple[str, ...]) -> list[str]:
        return [str(path.relative_to(ROOT)) for path in graph.sources(roots)]

    common = files((CLI,))
    rules, targets = [], []

    def code(variable: str, roots: tuple[str, ...]) -> str:
        """``SOURCES_<variable>`` defined in ``rules``: the CLI's files, then the rule's own."""
        rules.extend(_variable(f"SOURCES_{variable}",
                               ["$(SOURCES_cli)", *(path for path in files(roots) if path not in common)]))
        return f"$(SOURCES_{variable})"

    for item in STAGES:
        key = item.command.replace("-", "_")
        upstream = [f"$(RUNDIR)/{inp.artifact}.npz" for inp in item.inputs]
        written = [file for figure in item.figures for file in figure.files if file != item.target]
        rules.append(f"# {item.command}: {item.help}")
        if written:
            rules.append(f"# Also writes {', '.join(written)}.")
        rules.append(f"TARGET_{key} := $(RUNDIR)/{item.target}")
        prerequisites = [*upstream, f"$(call section,{' '.join(item.sections)})", code(key, sources(item))]
        if not upstream:
            prerequisites.append("$(INSTALLED)")
        rules += [f"$(RUNDIR)/{item.target}: {' '.join(prerequisites)}",
                  f"\t$(JATTN) {item.command} $(COMMON)", ""]
        if item.in_all:
            targets.append(f"$(RUNDIR)/{item.target}")
        if not (item.figures and item.artifact):
            continue
        # One rule (a grouped target: one recipe makes them all) for what `jattn draw` draws.
        drawn = [f"$(RUNDIR)/{figure.files[0]}" for figure in item.figures]
        own = [name for name in names if any(name in figure.sections for figure in item.figures)]
        later = [name for figure in item.figures for name in figure.after]
        rules.append(f"# {item.command}'s figures, drawn again alone when their code"
                     + (f" or `{' '.join(own)}`" if own else "") + " changed"
                     + (f", and after {', '.join(later)}, which they also read" if later else "") + ".")
        rules.append(f"FIGURES_{key} := {' '.join(drawn)}")
        prerequisites = [f"$(RUNDIR)/{name}.npz" for name in (item.artifact, *later)]
        prerequisites += [f"$(call section,{' '.join(own)})"] if own else []
        prerequisites.append(code(f"draw_{key}", sources(item, redraw=True)))
        rules += [f"{' '.join(drawn)}{' &:' if len(drawn) > 1 else ':'} {' '.join(prerequisites)}",
                  f"\t$(JATTN) draw {item.command} $(COMMON)", ""]
        if item.in_all:
            targets += drawn
    head = ["# Generated by `python -m jattn.registry makefile` from jattn/registry.py and the imports of",
            "# the code each rule runs (jattn/imports.py): do not edit; `make registry` rewrites it.",
            f"SECTION_NAMES := {' '.join(names)}", *_variable("STAGE_TARGETS", targets),
            "# What every rule runs: the CLI, a stage's execution, the registry, the config.",
            *_variable("SOURCES_cli", common), ""]
    return "\n".join(head + rules)


def main(argv: list[str]) -> int:
    if argv != ["makefile"]:
        print("usage: python -m jattn.registry makefile", file=sys.stderr)
        return 2
    sys.stdout.write(makefile())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
