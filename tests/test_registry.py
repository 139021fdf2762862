"""The stage registry is the one declaration of each stage: the CLI, the artifacts and the
Makefile agree with it."""

import dataclasses
import re

import typer

from jattn import registry
from jattn.cli import app
from jattn.config import Config
from tests.conftest import ROOT

SECTIONS = {field.name for field in dataclasses.fields(Config)}


def test_stages_mk_is_what_the_registry_generates():
    assert (ROOT / "stages.mk").read_text() == registry.makefile(), \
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
            [f"$(RUNDIR)/{inp.artifact}.npz" for inp in stage.inputs]
        assert f"$(call section,{' '.join(stage.sections)})" in rule.group(1)


def test_every_stage_command_comes_from_the_registry():
    commands = {command.name for command in typer.main.get_command(app).commands.values()}
    assert commands == {stage.command for stage in registry.STAGES} | {"draw", "sweep", "export-headpose",
                                                                        "import-headpose", "video"}


def test_each_stage_declares_a_real_module_sections_and_upstream():
    made: set[str] = set()
    for stage in registry.STAGES:
        assert set(stage.sections) <= SECTIONS and "run" in stage.sections
        for inp in stage.inputs:
            assert inp.artifact in made, f"{stage.command} reads {inp.artifact} before it is made"
            assert set(inp.match) <= SECTIONS
        if stage.artifact:
            module = stage.load()
            assert module.SCHEMA.startswith(f"jattn.{stage.artifact}/") and callable(module.run)
            made.add(stage.artifact)
            assert registry.producer(stage.artifact) is stage
        for figure in stage.figures:
            assert callable(registry.resolve(figure.draw)) and figure.files
            assert set(figure.sections) <= SECTIONS
        if stage.afterword:
            assert callable(registry.resolve(stage.afterword))


def test_stage_options_do_not_shadow_the_common_ones():
    from jattn.cli import COMMON

    for stage in registry.STAGES:
        assert not {option.name for option in stage.options} & set(COMMON)
