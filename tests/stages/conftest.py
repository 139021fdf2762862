"""The ci pipeline, built once per test session -- once for all pytest-xdist workers -- for every
stage test that reads it.

``run_dir`` is shared: tests only read it. A test whose stages write (a stage run again, a
``--run`` folder beside it, a figure redrawn) takes ``own_run``, a copy of its own.
"""

import os
import shutil
from pathlib import Path

import pytest

from jattn.cli import main
from tests.conftest import CI_CONFIG, shared_once

CI = ["--config", str(CI_CONFIG), "--quiet"]
STAGES = ("babble", "train-reach", "point", "reach-curve", "collect-headpose", "train-rbfn", "evaluate")


def _pipeline(folder: Path) -> None:
    before = os.getcwd()
    os.chdir(folder)
    try:
        for stage in STAGES:
            assert main([stage, *CI]) == 0, stage
    finally:
        os.chdir(before)


@pytest.fixture(scope="session")
def run_dir(tmp_path_factory) -> Path:
    """runs/ci of the ci pipeline (read only: see ``own_run``)."""
    return shared_once(tmp_path_factory, "pipeline", _pipeline) / "runs" / "ci"


@pytest.fixture
def own_run(run_dir, tmp_path, monkeypatch) -> Path:
    """A copy of the ci pipeline's run, tmp_path/runs/ci, with the working directory at tmp_path:
    for tests whose stages write (into runs/ci or a run beside it)."""
    copy = tmp_path / "runs" / "ci"
    shutil.copytree(run_dir, copy)
    monkeypatch.chdir(tmp_path)
    return copy
