"""The stage registry is the one declaration of each stage: the CLI, the artifacts and the
Makefile agree with it."""

import dataclasses
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import typer

from jattn import registry
from jattn.cli import app
from jattn.config import Config
from jattn.make import rules
from jattn.make.sources import Imports
from jattn.make.stamps import stamp
from tests.conftest import DEFAULT_CONFIG, ROOT

SECTIONS = {field.name for field in dataclasses.fields(Config)}


def test_stages_mk_is_what_the_registry_generates():
    assert (ROOT / "stages.mk").read_text() == rules.makefile(), \
        "stages.mk is stale: run `make registry` and commit it"


def test_the_makefile_builds_every_stage_from_stages_mk_and_nothing_by_hand():
    makefile = (ROOT / "Makefile").read_text()
    assert "include stages.mk" in makefile and "all: $(STAGE_TARGETS)" in makefile
    assert not re.search(r"^\$\(RUNDIR\)/\S+\.npz\s*:", makefile, re.MULTILINE), "an artifact rule by hand"
    stages_mk = (ROOT / "stages.mk").read_text()
    for stage in registry.STAGES:
        rule = re.search(rf"^\$\(RUNDIR\)/{re.escape(stage.target)}: (.*)$", stages_mk, re.MULTILINE)
        prerequisites = rule.group(1).split()
        assert [p for p in prerequisites if p.endswith(".npz")] == \
            [f"$(RUNDIR)/{inp.kind.name}.npz" for inp in stage.inputs]
        assert f"$(call section,{' '.join(stage.sections)})" in rule.group(1)


def test_every_stage_command_comes_from_the_registry():
    commands = {command.name for command in typer.main.get_command(app).commands.values()}
    assert commands == {stage.command for stage in registry.STAGES} | {"draw", "sweep", "calibrate",
                                                                        "export-headpose", "import-headpose",
                                                                        "video"}


def test_each_stage_declares_a_real_module_sections_and_upstream():
    made: set[str] = set()
    for stage in registry.STAGES:
        assert set(stage.sections) <= SECTIONS and "run" in stage.sections
        for inp in stage.inputs:
            assert inp.kind.name in made, f"{stage.command} reads {inp.kind.name} before it is made"
            assert set(inp.match) <= SECTIONS
        if stage.artifact:
            assert callable(stage.load().run)
            assert stage.kind.schema.startswith(f"jattn.{stage.artifact}/")
            made.add(stage.artifact)
            assert registry.producer(stage.kind) is stage
        for figure in stage.figures:
            assert callable(registry.resolve(figure.draw)) and figure.files
            assert set(figure.sections) <= SECTIONS
        if stage.afterword:
            assert callable(registry.resolve(stage.afterword))


def test_stage_options_do_not_shadow_the_common_ones():
    from jattn.cli import COMMON

    for stage in registry.STAGES:
        assert not {option.name for option in stage.options} & set(COMMON)


def _sources(command: str, redraw: bool = False) -> set[str]:
    roots = rules.roots(registry.stage(command), redraw)
    return {str(path.relative_to(ROOT)) for path in Imports().sources(roots)}


def test_a_rule_depends_on_the_code_it_runs_and_not_on_the_rest():
    compare = _sources("compare-learners")
    assert {"jattn/stages/compare_learners.py", "jattn/learning/passive.py",  # its module, what it imports
            "jattn/cli.py", "jattn/execution.py", "jattn/registry.py", "jattn/config/loader.py",
            "jattn/artifacts/__init__.py", "jattn/__init__.py", "jattn/stages/__init__.py"} <= compare
    assert "jattn/figures/learners.py" not in compare  # its figure has a redraw rule of its own
    collect = _sources("collect-headpose")
    assert {"jattn/stages/collect_headpose.py", "jattn/world/scene.py", "jattn/artifacts/kinds.py"} <= collect
    # Neither another stage's code (its upstream artifacts are read through their kinds), nor
    # figure code, nor commands of the CLI that no stage runs.
    assert {path for path in collect if path.startswith("jattn/stages/")} == {
        "jattn/stages/__init__.py", "jattn/stages/collect_headpose.py"}
    assert not {"jattn/learning/passive.py", "jattn/figures/learners.py", "jattn/figures/social_delay.py",
                "jattn/figures/report.py", "jattn/figures/video.py", "jattn/sweep/runner.py"} & collect
    assert not {path for path in _sources("evaluate") if path.startswith("jattn/stages/")} - {
        "jattn/stages/__init__.py", "jattn/stages/evaluate.py"}
    fig8 = _sources("compare-learners", redraw=True)
    assert {"jattn/figures/learners.py", "jattn/figures/plots.py"} <= fig8
    assert not {path for path in fig8 if path.startswith("jattn/stages/")}  # drawn from the artifact
    assert "data/paper.yaml" in fig8  # learners.py draws the paper's curve from it (via figures.report)
    assert not any(path.startswith("data/") for path in collect)
    report = _sources("evaluate", redraw=True)
    assert {"jattn/figures/report.py", "jattn/figures/attention.py", "data/paper.yaml",
            "data/earlier_world.yaml", "data/noiseless_world.yaml"} <= report
    assert "jattn/figures/learners.py" not in report


def test_the_cli_the_rules_start_from_is_the_console_script():
    pyproject = (ROOT / "pyproject.toml").read_text()
    script = re.search(r'^\[project\.scripts\]\njattn = "(.*)"$', pyproject, re.MULTILINE)
    assert script and script.group(1) == rules.CLI
    assert callable(registry.resolve(rules.CLI)) and callable(registry.resolve(rules.DRAW))


def test_imports_follow_what_runs(tmp_path):
    """On a small package: relative and submodule imports, imports in functions once something
    that runs names the function, package __init__ files, data files; not TYPE_CHECKING imports,
    the __main__ block, nor an uncalled function's imports."""
    files = {
        "jattn/__init__.py": "",
        "jattn/a/__init__.py": "from jattn.core import tool\n",
        "jattn/a/run.py": ("from __future__ import annotations\n"
                           "from typing import TYPE_CHECKING\n"
                           "from . import helper\n"
                           "from .. import b\n"
                           "if TYPE_CHECKING:\n    from jattn import typed\n"
                           "def used():\n    from jattn.lazy import thing\n    return thing()\n"
                           "def unused():\n    import jattn.other\n"
                           "VALUE = used\n"
                           "if __name__ == '__main__':\n    from jattn import script\n"),
        "jattn/a/helper.py": "PAPER = 'numbers.yaml'\n",
        "jattn/b.py": "", "jattn/core/__init__.py": "", "jattn/core/tool.py": "",
        "jattn/lazy.py": "from jattn.deep import inner\ndef thing():\n    return inner()\n",
        "jattn/deep.py": "def inner():\n    from jattn import deeper\n",
        "jattn/deeper.py": "", "jattn/typed.py": "", "jattn/other.py": "", "jattn/script.py": "",
        "data/numbers.yaml": "", "data/unread.yaml": "",
    }
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)

    def reached(*roots: str) -> set[str]:
        return {str(path.relative_to(tmp_path)) for path in Imports(tmp_path).sources(roots)}

    assert reached("jattn.a.run") == {
        "jattn/__init__.py", "jattn/a/__init__.py", "jattn/a/run.py", "jattn/a/helper.py", "jattn/b.py",
        "jattn/core/__init__.py", "jattn/core/tool.py", "jattn/lazy.py", "jattn/deep.py", "jattn/deeper.py",
        "jattn/other.py", "data/numbers.yaml"}  # the whole module: unused() may run too
    assert reached("jattn.a.run:VALUE") == reached("jattn.a.run") - {"jattn/other.py"}
    assert reached("jattn.b") == {"jattn/__init__.py", "jattn/b.py"}
    # A name brings its body (and what it names), importing the module only its top level.
    assert reached("jattn.lazy:thing") - reached("jattn.lazy:nothing") == {"jattn/deeper.py"}
    assert "jattn/typed.py" not in reached("jattn.a.run")
    (tmp_path / "jattn/deep.py").write_text("def inner():\n    from jattn import deeper, typed\n")
    assert "jattn/typed.py" in reached("jattn.a.run")  # an import added: stages.mk would be stale


def _make_plan(run: Path, installed: Path, modified: str | None = None) -> list[str]:
    """What ``make -n all`` would run for the run folder ``run`` (stage commands, without the
    common options), pretending ``modified`` was just edited (``make -W``)."""
    env = {key: value for key, value in os.environ.items() if not key.startswith("MAKE")}
    args = ["make", "-n", *(["-W", modified] if modified else []), f"RUN={run.name}", f"RUNDIR={run}",
            f"INSTALLED={installed}", f"BIN={Path(sys.executable).parent}", "all"]
    done = subprocess.run(args, cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return sorted(line.split("jattn ", 1)[1].split(" --config")[0] for line in done.stdout.splitlines()
                  if "jattn " in line)


@pytest.mark.skipif(shutil.which("make") is None, reason="needs GNU make")
def test_an_edit_reruns_only_what_it_can_change(tmp_path):
    """On a run whose every target is up to date (empty files, newer than their prerequisites, in
    a folder of the test's own: runs/ is not touched), ``make -n -W <file>`` plans only the rules
    whose code includes the file."""
    run, installed = tmp_path / "plan-check", tmp_path / ".installed"
    stamp(DEFAULT_CONFIG, run)  # make's stamp rule then finds every section unchanged
    now = time.time()
    installed.touch()
    os.utime(installed, (now - 3, now - 3))  # newer than pyproject.toml, older than the run
    for path in (run / ".config").iterdir():
        os.utime(path, (now - 2, now - 2))
    made = [f"{item.artifact}.npz" for item in registry.STAGES if item.artifact]  # upstream first
    made += [name for item in registry.STAGES for figure in item.figures for name in figure.files]
    for order, name in enumerate(made):
        (run / name).parent.mkdir(parents=True, exist_ok=True)
        (run / name).touch()
        os.utime(run / name, (now - 1 + order / 1000,) * 2)
    assert _make_plan(run, installed) == []
    # A learner: Fig. 8's race again, its figures and the report that reads its record.
    assert _make_plan(run, installed, "jattn/learning/passive.py") == [
        "compare-learners", "draw compare-learners", "draw evaluate"]
    # A figure's code: that figure drawn again, nothing else.
    assert _make_plan(run, installed, "jattn/figures/learners.py") == ["draw compare-learners"]
    assert _make_plan(run, installed, "jattn/figures/report.py") == [
        "draw compare-learners", "draw evaluate"]  # Fig. 8 draws the paper's curve with its loader
    # The world: every stage, and every figure after its stage (make -n cannot know that the stage
    # draws them itself; a real run finds them newer than the artifact and leaves them).
    everything = sorted([item.command for item in registry.STAGES if item.in_all] +
                        [f"draw {item.command}" for item in registry.STAGES
                         if item.in_all and item.figures and item.artifact])
    assert _make_plan(run, installed, "jattn/world/scene.py") == everything
