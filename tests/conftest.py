import os
import shutil
import traceback
from collections.abc import Callable
from pathlib import Path

import pytest
from filelock import FileLock

from jattn.config import Config, load_config
from jattn.core.paths import RUNS_VARIABLE

# Every test's runs/ is in its working directory (jattn's default is the checkout's runs/): each
# test that runs stages works in a folder of its own (``in_tmp``, ``own_run``). Set before any
# test starts, so that the commands the tests start as subprocesses read it too.
os.environ[RUNS_VARIABLE] = "runs"

ROOT = Path(__file__).resolve().parent.parent
CI_CONFIG = ROOT / "configs" / "ci.yaml"
DEFAULT_CONFIG = ROOT / "configs" / "default.yaml"


def shared_once(tmp_path_factory, name: str, build: Callable[[Path], None]) -> Path:
    """A folder ``build(folder)`` filled once per test session, whatever the number of pytest-xdist
    workers: the first worker to ask builds it in the session's folder, which every worker
    shares; the others wait for it and reuse it (pytest-xdist's "making session-scoped fixtures
    execute only once"). A build that failed fails every later asker at once, rather than being
    tried again by each. Without xdist: a folder of the session's own."""
    if os.environ.get("PYTEST_XDIST_WORKER") is None:
        folder = tmp_path_factory.mktemp(name)
        build(folder)
        return folder
    root = tmp_path_factory.getbasetemp().parent  # popen-gw<N>'s parent: one per session
    folder, done, failed = root / name, root / f"{name}.done", root / f"{name}.failed"
    with FileLock(root / f"{name}.lock"):
        if failed.exists():
            pytest.fail(f"{name}: its build failed earlier in this session:\n{failed.read_text()}",
                        pytrace=False)
        if not done.exists():
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir()
            try:
                build(folder)
            except BaseException:
                failed.write_text(traceback.format_exc())
                raise
            done.touch()
    return folder


@pytest.fixture(scope="session")
def ci_config() -> Config:
    return load_config(CI_CONFIG)


@pytest.fixture
def in_tmp(tmp_path, monkeypatch) -> Path:
    """Run in an empty folder, so runs/ is created there."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


def ideal_camera(world):
    """``world`` with Nico's camera sensor off: the renderer's pixels, for tests of geometry."""
    import dataclasses

    return dataclasses.replace(world, camera=dataclasses.replace(world.camera, noise=0.0))


# Test files of the shared ci pipeline whose tests cost the most, most first (tens of CPU seconds
# each: films, the statistical world's two evaluations, stages run twice).
EXPENSIVE = ("test_video.py", "test_statistical_mode.py", "test_jobs.py", "test_compare_learners.py")


def pytest_collection_modifyitems(items):
    """The tests of the shared ci pipeline first, its most expensive ones at their head, the
    others after (each group in its order). With pytest-xdist's work stealing, the first worker
    builds the pipeline at once while the other runs the rest; whoever runs out of work takes
    over the end of the other's queue -- the cheap tests, not a long one left for last."""
    def order(item) -> tuple[bool, int]:
        shared = "run_dir" in getattr(item, "fixturenames", ())
        name = item.path.name
        return not shared, EXPENSIVE.index(name) if name in EXPENSIVE else len(EXPENSIVE)

    items.sort(key=order)
