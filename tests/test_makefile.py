"""The Makefile on a fresh clone: `make -n all` plans without writing anything."""

import os
import shutil
import subprocess

import pytest

from tests.conftest import ROOT


@pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(), reason="needs a git checkout")
def test_make_n_all_on_a_fresh_clone_exits_0_and_writes_nothing(tmp_path):
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(clone)], check=True)
    env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MAKELEVEL", "MFLAGS")}
    plan = subprocess.run(["make", "-n", "all"], cwd=clone, env=env, capture_output=True, text=True)
    assert plan.returncode == 0, plan.stderr
    assert "-m venv .venv" in plan.stdout
    assert "jattn babble --config configs/default.yaml --run default" in plan.stdout
    left = subprocess.run(["git", "status", "--porcelain", "--ignored"], cwd=clone, capture_output=True,
                          text=True)
    assert left.stdout == ""  # no .venv, no runs/, no bytecode
