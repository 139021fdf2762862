"""``stages.mk``, the Makefile's per-stage and per-figure rules, written from the stage registry:
``python -m jattn.make.rules > stages.mk`` (``make registry``; a test says when it is stale).

Each rule depends on its stage's upstream artifacts, the config stamps of the sections it reads
(``stamps``) and the files of the code it runs (``sources``), so an edit reruns only what it
could have changed.
"""

from __future__ import annotations

import dataclasses
import sys

from jattn.config import Config
from jattn.make.sources import ROOT, Imports
from jattn.registry import STAGES, Stage

# What every recipe runs: the ``jattn`` console script (``[project.scripts]`` in pyproject.toml),
# which dispatches to the stage's command; a redraw rule's recipe is its ``draw`` command.
CLI = "jattn.cli:main"
DRAW = "jattn.cli:draw"


def roots(item: Stage, redraw: bool = False) -> tuple[str, ...]:
    """Where the code a rule of ``item`` runs starts (``sources.Imports``): the CLI and the
    stage's module, or -- for its redraw rule -- the ``draw`` command and its figures' ``draw``
    functions. Upstream artifacts are read through their kinds (``artifacts/kinds``), not
    through the modules that wrote them, so another stage's code is never among them."""
    drawn = [figure.draw for figure in item.figures]
    if redraw:
        return (CLI, DRAW, *drawn)
    if not item.module:  # a stage that only draws: its rule is its figures'
        return (CLI, *drawn)
    # Its recipe draws the figures too, but their code cannot change the artifact: the redraw
    # rule, downstream of it, depends on that code and draws them again.
    return (CLI, item.module, *([item.afterword] if item.afterword else []))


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
    runs and the ``data/`` files that code reads (``sources``), not on the whole package."""
    names = [field.name for field in dataclasses.fields(Config)]
    graph = Imports()

    def files(starts: tuple[str, ...]) -> list[str]:
        return [str(path.relative_to(ROOT)) for path in graph.sources(starts)]

    common = files((CLI,))
    rules, targets = [], []

    def code(variable: str, starts: tuple[str, ...]) -> str:
        """``SOURCES_<variable>`` defined in ``rules``: the CLI's files, then the rule's own."""
        rules.extend(_variable(f"SOURCES_{variable}",
                               ["$(SOURCES_cli)", *(path for path in files(starts) if path not in common)]))
        return f"$(SOURCES_{variable})"

    for item in STAGES:
        key = item.command.replace("-", "_")
        upstream = [f"$(RUNDIR)/{inp.kind.name}.npz" for inp in item.inputs]
        written = [file for figure in item.figures for file in figure.files if file != item.target]
        rules.append(f"# {item.command}: {item.help}")
        if written:
            rules.append(f"# Also writes {', '.join(written)}.")
        rules.append(f"TARGET_{key} := $(RUNDIR)/{item.target}")
        prerequisites = [*upstream, f"$(call section,{' '.join(item.sections)})", code(key, roots(item))]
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
        later = [kind.name for figure in item.figures for kind in figure.after]
        rules.append(f"# {item.command}'s figures, drawn again alone when their code"
                     + (f" or `{' '.join(own)}`" if own else "") + " changed"
                     + (f", and after {', '.join(later)}, which they also read" if later else "") + ".")
        rules.append(f"FIGURES_{key} := {' '.join(drawn)}")
        prerequisites = [f"$(RUNDIR)/{name}.npz" for name in (item.artifact, *later)]
        prerequisites += [f"$(call section,{' '.join(own)})"] if own else []
        prerequisites.append(code(f"draw_{key}", roots(item, redraw=True)))
        rules += [f"{' '.join(drawn)}{' &:' if len(drawn) > 1 else ':'} {' '.join(prerequisites)}",
                  f"\t$(JATTN) draw {item.command} $(COMMON)", ""]
        if item.in_all:
            targets += drawn
    head = ["# Generated by `python -m jattn.make.rules` from jattn/registry.py and the imports of the",
            "# code each rule runs (jattn/make/sources.py): do not edit; `make registry` rewrites it.",
            f"SECTION_NAMES := {' '.join(names)}", *_variable("STAGE_TARGETS", targets),
            "# What every rule runs: the CLI, a stage's execution, the registry, the config.",
            *_variable("SOURCES_cli", common), ""]
    return "\n".join(head + rules)


def main(argv: list[str]) -> int:
    if argv:
        print("usage: python -m jattn.make.rules > stages.mk", file=sys.stderr)
        return 2
    sys.stdout.write(makefile())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
