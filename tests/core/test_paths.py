"""jattn's own files are found from the package, never from the working directory."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from jattn.core import paths
from tests.conftest import ROOT
from tests.stages.conftest import run_dir  # noqa: F401  (read only)


def _python(code: str, cwd: Path, **env: str) -> str:
    """``code``'s output in a fresh interpreter started in ``cwd``, without the tests' JATTN_RUNS."""
    environment = {key: value for key, value in os.environ.items() if key != paths.RUNS_VARIABLE}
    done = subprocess.run([sys.executable, "-c", code], cwd=cwd, env={**environment, **env},
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_from_any_folder_the_runs_and_the_default_config_are_the_checkouts(tmp_path):
    code = ("from jattn.core import paths; print(paths.runs()); print(paths.default_config()); "
            "print(paths.data_file('paper.yaml'))")
    assert _python(code, tmp_path).splitlines() == [str(ROOT / "runs"), str(ROOT / "configs" / "default.yaml"),
                                                    str(ROOT / "data" / "paper.yaml")]
    # In the checkout, the runs folder is said as it is seen from there.
    assert _python(code, ROOT).splitlines()[0] == "runs"


def test_jattn_runs_names_another_folder_a_relative_one_from_the_working_directory(tmp_path):
    code = "from jattn.core import paths; print(paths.run_folder('mine').absolute())"
    elsewhere = tmp_path / "elsewhere"
    assert _python(code, tmp_path, JATTN_RUNS=str(elsewhere)) == str(elsewhere / "mine")
    assert _python(code, tmp_path, JATTN_RUNS="runs") == str(tmp_path / "runs" / "mine")


def test_a_project_is_a_folder_with_the_projects_files(tmp_path):
    assert paths._is_project(ROOT) and not paths._is_project(tmp_path)
    (tmp_path / "configs").mkdir()
    shutil.copy(ROOT / "configs" / "default.yaml", tmp_path / "configs")
    assert not paths._is_project(tmp_path)  # a config alone is not a checkout
    (tmp_path / "pyproject.toml").write_text("")
    assert paths._is_project(tmp_path)


def test_gymnasium_makes_the_environment_from_any_folder(run_dir, tmp_path):  # noqa: F811
    """With no config named, the environment reads the project's default config and the default
    run's forward model from the runs folder, whatever the working directory."""
    runs = tmp_path / "runs" / "default"
    runs.mkdir(parents=True)
    for name in ("babble", "reach_model"):  # the ci run's model: made for the default config's world
        for suffix in (".npz", ".yaml"):
            shutil.copy(run_dir / f"{name}{suffix}", runs)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    printed = _python("import gymnasium, jattn.envs\n"
                      "env = gymnasium.make('jattn/GazeFollowing-v0')\n"
                      "print(env.unwrapped.config.run.name, env.action_space)", elsewhere,
                      JATTN_RUNS=str(tmp_path / "runs"))
    assert printed == "default Discrete(7)"
