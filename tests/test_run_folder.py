"""What a run folder promises (docs/artifacts.md): an artifact is replaced whole or not at all,
whatever stops its writer; one writer per artifact; what cannot be written is said before the
compute, in one line."""

import errno
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import jattn.artifacts.store as artifacts
from jattn.artifacts.kinds import BABBLE
from jattn.artifacts.run_folder import prepare
from jattn.artifacts.store import read_header, write_artifact
from jattn.cli import main
from jattn.core.errors import InputError
from tests.conftest import CI_CONFIG, ROOT

SCHEMA = "jattn.babble/1"


def _write(run_dir, value):
    """An artifact whose arrays and header both carry ``value``: a mix would show."""
    return write_artifact(run_dir, "babble", {"joint_angles": np.full((3, 6), float(value))}, schema=SCHEMA,
                          seed=int(value), config={"babble": {"samples": 3}}, metrics={"value": value})


def _held(run_dir, seeded=True) -> int:
    """The value of the artifact the run holds, after checking its arrays and header agree."""
    artifact = BABBLE.load(run_dir)
    value = artifact.metrics["value"]
    np.testing.assert_array_equal(artifact.arrays["joint_angles"], np.full((3, 6), float(value)))
    assert artifact.meta["seed"] == value or not seeded
    assert read_header(run_dir, "babble")["metrics"]["value"] == value
    return value


def _steps(tmp_path) -> list[str]:
    """The steps of one write of an artifact over another, in order."""
    done = []
    original = artifacts._step
    artifacts._step = done.append
    try:
        _write(tmp_path / "steps", 1)
        done.clear()
        _write(tmp_path / "steps", 2)
    finally:
        artifacts._step = original
    return done


KILLER = textwrap.dedent("""
    import os, signal, sys
    import numpy as np
    import jattn.artifacts.store as artifacts
    from pathlib import Path
    stop_after = sys.argv[2]
    def step(done):
        if done == stop_after:
            os.kill(os.getpid(), signal.SIGKILL)
    artifacts._step = step
    artifacts.write_artifact(Path(sys.argv[1]), "babble", {"joint_angles": np.full((3, 6), 2.0)},
                             schema="jattn.babble/1", seed=2, config={"babble": {"samples": 3}},
                             metrics={"value": 2})
""")


def test_a_writer_killed_after_any_step_leaves_the_old_or_the_new_artifact(tmp_path):
    steps = _steps(tmp_path)
    assert steps == [".babble.yaml.pending written", ".babble.yaml.pending replaced", "babble.npz written",
                     "babble.npz replaced", "babble.yaml replaced"]
    for index, step in enumerate(steps):
        run_dir = tmp_path / f"kill{index}"
        _write(run_dir, 1)
        killed = subprocess.run([sys.executable, "-c", KILLER, str(run_dir), step], cwd=ROOT)
        assert killed.returncode == -9, step
        # Until the npz is renamed into place the run holds the old artifact; from then on the new.
        expected = 2 if index >= steps.index("babble.npz replaced") else 1
        assert _held(run_dir) == expected, step
        _write(run_dir, 3)  # and the next writer replaces it as if nothing had happened
        assert _held(run_dir) == 3
        assert not list(run_dir.glob(".babble.*")), "a write cleans up what a killed one left"


def test_a_header_left_pending_is_put_in_its_place_by_the_next_reader(tmp_path):
    run_dir = tmp_path / "run"
    _write(run_dir, 1)
    killed = subprocess.run([sys.executable, "-c", KILLER, str(run_dir), "babble.npz replaced"], cwd=ROOT)
    assert killed.returncode == -9
    assert (run_dir / ".babble.yaml.pending").is_file()
    assert _held(run_dir) == 2
    assert not (run_dir / ".babble.yaml.pending").exists()
    assert "value: 2" in (run_dir / "babble.yaml").read_text()


def _failing_replace(monkeypatch, suffix, error):
    real = os.replace

    def replace(source, target):
        if str(target).endswith(suffix):
            raise OSError(error, os.strerror(error), str(target))
        return real(source, target)

    monkeypatch.setattr(artifacts.os, "replace", replace)


def test_a_header_that_cannot_be_replaced_leaves_the_new_artifact_loadable(tmp_path, monkeypatch):
    _write(tmp_path, 1)
    _failing_replace(monkeypatch, "/babble.yaml", errno.EPERM)
    with pytest.raises(InputError, match=r"babble.npz is written but .*babble.yaml could not be replaced "
                                         r"\(Operation not permitted\)"):
        _write(tmp_path, 2)
    assert _held(tmp_path) == 2  # from the pending header (the rename still fails: left pending)
    monkeypatch.undo()
    assert _held(tmp_path) == 2 and not (tmp_path / ".babble.yaml.pending").exists()


def test_an_npz_that_cannot_be_written_leaves_the_old_artifact(tmp_path, monkeypatch):
    _write(tmp_path, 1)
    _failing_replace(monkeypatch, "/babble.npz", errno.EACCES)
    with pytest.raises(InputError, match=r"cannot write .*babble.npz \(Permission denied\); the run still "
                                         r"holds its previous babble"):
        _write(tmp_path, 2)
    monkeypatch.undo()
    assert _held(tmp_path) == 1


def test_a_full_disk_leaves_the_old_artifact_and_no_temporary_file(tmp_path, monkeypatch):
    _write(tmp_path, 1)

    def full(done):
        if done == "babble.npz written":
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(artifacts, "_step", full)
    with pytest.raises(InputError, match=r"\(No space left on device\); the run still holds its previous"):
        _write(tmp_path, 2)
    monkeypatch.undo()
    assert _held(tmp_path) == 1
    assert not list(tmp_path.glob(".*.tmp"))


WRITER = textwrap.dedent("""
    import sys, time, types
    import numpy as np
    from jattn.cli import main
    tag = int(sys.argv[1])
    def run(config, gui=False, progress=None):
        time.sleep(0.4)  # long enough for the other writer to arrive while this one computes
        return {"joint_angles": np.full((3, 6), float(tag))}, {"value": tag}
    # babble's module, without the simulator it would start (the CLI, locks and writes are real).
    stage = types.ModuleType("jattn.stages.babble")
    stage.run = run
    sys.modules["jattn.stages.babble"] = stage
    sys.exit(main(["babble", "--config", sys.argv[2], "--run", "conc", "--quiet"]))
""")


def test_two_writers_of_one_artifact_never_mix_and_the_second_is_told_who_writes(tmp_path):
    conflicts = 0
    for trial in range(8):  # two processes started together meet in most trials
        writers = [subprocess.Popen([sys.executable, "-c", WRITER, str(tag), str(CI_CONFIG)], cwd=tmp_path,
                                    stderr=subprocess.PIPE, text=True)
                   for tag in (trial * 2 + 1, trial * 2 + 2)]
        results = [(writer.wait(), writer.stderr.read()) for writer in writers]
        for writer in writers:
            writer.stderr.close()
        held = _held(tmp_path / "runs" / "conc", seeded=False)  # loads, and arrays and header agree
        codes = sorted(code for code, _ in results)
        if codes == [0, 2]:
            conflicts += 1
            by_code = sorted(zip(writers, results, strict=True), key=lambda pair: pair[1][0])
            (winner, _), (_, (_, line)) = by_code
            assert held == int(winner.args[3])
            assert line.strip() == (f"error: runs/conc/babble.npz is being written by pid {winner.pid} "
                                    "(`jattn babble`); wait for it to finish, or write to another run "
                                    "with --run NAME")
        else:
            assert codes == [0, 0], results  # one after the other: the later one's artifact is held
    assert conflicts >= 4, "the writers hardly ever met: the test tested little"


def _refused(capsys, *args, expect):
    code = main([*args, "--config", str(CI_CONFIG), "--quiet"])
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and lines[0].startswith("error: "), err
    assert expect in lines[0], lines[0]
    assert "Traceback" not in out + err


def test_a_run_name_too_long_for_the_filesystem_is_one_line(capsys, in_tmp):
    _refused(capsys, "babble", "--run", "r" * 300, expect="is 300 characters long; use a name of at most 200")
    assert not (in_tmp / "runs").exists()


def test_a_file_where_the_run_folder_should_be_is_refused_before_the_compute(capsys, in_tmp, monkeypatch):
    (in_tmp / "runs").mkdir()
    (in_tmp / "runs" / "afile").write_text("not a run")
    import jattn.stages.babble as babble

    monkeypatch.setattr(babble, "run", lambda *a, **k: pytest.fail("computed before refusing"))
    _refused(capsys, "babble", "--run", "afile", expect="runs/afile is a file, not a folder")
    assert (in_tmp / "runs" / "afile").read_text() == "not a run"


def test_an_unwritable_run_folder_is_refused_before_the_compute(capsys, in_tmp, monkeypatch):
    (in_tmp / "runs" / "ro").mkdir(parents=True)
    import jattn.artifacts.run_folder as run_folder
    import jattn.stages.babble as babble

    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(babble, "run", lambda *a, **k: pytest.fail("computed before refusing"))
    monkeypatch.setattr(run_folder.tempfile, "mkstemp", read_only)
    _refused(capsys, "babble", "--run", "ro", expect="cannot write in runs/ro (Read-only file system)")


def test_a_folder_where_an_artifact_file_should_be_is_refused(tmp_path):
    (tmp_path / "babble.npz").mkdir()
    with pytest.raises(InputError, match="babble.npz is a folder"):
        prepare(tmp_path, "babble")
