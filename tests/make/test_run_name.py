"""make's run folder is the config's run.name, read without PyYAML (jattn/make/run_name.py)."""

import subprocess
import sys

import pytest

from jattn.config import load_config
from jattn.core.errors import InputError
from jattn.make.run_name import Unreadable, run_name
from jattn.make.stamps import stamp
from tests.conftest import ROOT

DEFAULT = ROOT / "configs" / "default.yaml"


CONFIGS = sorted(path for path in (ROOT / "configs").rglob("*.yaml")
                 if not {"sweeps", "calibrations"} & set(path.parts))


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_config_reads_as_the_loader_reads_it(path):
    """Its extends: chain followed as the loader follows it, to the same run.name."""
    assert run_name(path) == load_config(path).run.name


@pytest.mark.parametrize(
    "text, expected",
    [
        ("run: {name: mine}\n", "mine"),
        ("run: {seed: 3, 'name': \"x.y\"}  # a comment\n", "x.y"),
        ("# run:\n#   name: commented\nrun:\n  seed: 3\n  name: 'quoted-1'   # why\n", "quoted-1"),
        ("run:\n  seed: 2\n\n  name: b\nbabble:\n  samples: 60\n", "b"),
        ("run:\n  seed: 1\n", "default"),  # the default config names it
    ],
)
def test_the_reader_agrees_with_the_loader(tmp_path, text, expected):
    path = tmp_path / "c.yaml"
    path.write_text(f"extends: {DEFAULT}\n{text}")
    assert run_name(path) == expected == load_config(path).run.name


@pytest.mark.parametrize(
    "text",
    [
        "caregiver:\n  subjects:\n    M:\n      name: not-this\n",
        "run:\n  seed: 1\n  other:\n    name: not-this\n",
        "world:\n  name: not-this\n",
    ],
)
def test_a_name_outside_run_or_deeper_in_it_is_not_the_run_name(tmp_path, text):
    path = tmp_path / "c.yaml"
    path.write_text(text)  # extends nothing: RunConfig's default
    assert run_name(path) == "default"


def test_extends_is_followed_until_a_file_names_the_run(tmp_path):
    (tmp_path / "base.yaml").write_text(f"extends: {DEFAULT}\nrun:\n  name: base-run\n")
    (tmp_path / "mine.yaml").write_text("extends: base.yaml\nbabble:\n  samples: 60\n")
    assert run_name(tmp_path / "mine.yaml") == "base-run" == load_config(tmp_path / "mine.yaml").run.name


@pytest.mark.parametrize(
    "text",
    [
        "run: &a {name: x}\n",
        "run:\n  name: *a\n",
        "run:\n  name: |\n    x\n",
        "---\nrun: {name: x}\n",
        "run: {name: x,\n  seed: 1}\n",
        "run:\n  name: bad/na/me\n",
    ],
)
def test_what_the_reader_does_not_parse_is_said_not_guessed(tmp_path, text):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(Unreadable):
        run_name(path)


def test_the_command_prints_the_name_or_one_error_line(tmp_path):
    ok = subprocess.run(
        [sys.executable, "-B", "-m", "jattn.make.run_name", str(DEFAULT)], capture_output=True, text=True,
        cwd=ROOT)
    assert (ok.returncode, ok.stdout) == (0, "default\n")
    bad = subprocess.run(
        [sys.executable, "-B", "-m", "jattn.make.run_name", str(tmp_path / "nope.yaml")],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and bad.stderr.startswith("error: ")
    assert "RUN=NAME" in bad.stderr


def test_the_stamp_rule_refuses_a_name_the_loader_does_not_give(tmp_path):
    with pytest.raises(InputError, match="pass RUN=default to make"):
        stamp(DEFAULT, tmp_path / "runs" / "other", "other")
    assert not (tmp_path / "runs").exists()
    assert stamp(DEFAULT, tmp_path / "runs" / "default", "default")


def test_make_and_jattn_name_the_same_run_folder(tmp_path):
    """configs/mine.yaml extending the default with run.name mine: make plans runs/mine, as
    `jattn babble --config configs/mine.yaml` writes."""
    mine = tmp_path / "mine-config.yaml"
    mine.write_text(f"extends: {DEFAULT}\nrun: {{name: mine}}\n")
    plan = subprocess.run(["make", "-n", "all", f"CONFIG={mine}"], cwd=ROOT, capture_output=True, text=True)
    assert plan.returncode == 0, plan.stderr
    assert f"babble --config {mine} --run mine" in plan.stdout
    assert "runs/mine-config" not in plan.stdout
    assert load_config(mine).run.name == "mine"


def test_every_stage_rule_depends_on_the_config_stamps_of_its_sections():
    """A config edit reaches make through RUNDIR/.config/<section>.yaml: each stage's rule must list
    its sections' stamps (they vanished once, when `section` was defined after stages.mk was read,
    and no config edit reran anything). Also the tuning's winners: their file is a config file."""
    database = subprocess.run(["make", "-pn", "all"], cwd=ROOT, capture_output=True, text=True)
    assert database.returncode == 0, database.stderr
    rules = {line.split(":", 1)[0]: line for line in database.stdout.splitlines()
             if line.startswith("runs/default/") and line.split(":", 1)[0].endswith(".npz")}
    assert ".config/babble.yaml" in rules["runs/default/babble.npz"]
    assert ".config/evaluate.yaml" in rules["runs/default/evaluation.npz"]
    assert ".config/tuned.yaml" in rules["runs/default/learners.npz"]
    config_files = next(line for line in database.stdout.splitlines() if line.startswith("CONFIG_FILES :="))
    assert "data/learners_tuned.yaml" in config_files
