import numpy as np
import pytest
import yaml

from jattn.artifacts.kinds import BABBLE
from jattn.cli import main
from tests.conftest import CI_CONFIG


def _run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def _assert_refused(capsys, tmp, *args, expect=""):
    code, out, err = _run(capsys, *args)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert expect in lines[0]
    assert "Traceback" not in err + out
    assert not (tmp / "runs").exists(), "nothing may be written on bad input"


@pytest.mark.parametrize(("args", "expect"), [
    (["babble", "--samples", "-5"], "--samples"),
    (["babble", "--samples", "abc"], "--samples"),
    (["babble", "--bogus"], "--bogus"),
    (["babble", "--run", "../../x"], "--run '../../x': a run is one plain folder name"),
    (["babble", "--run", "a/b/c"], "--run 'a/b/c'"),
    (["babble", "--set", "world.toys={}"], "world.toys is empty"),
    (["babble", "--seed", "-1"], "--seed"),
    (["babble", "--config", "missing.yaml"], "missing.yaml not found"),
    (["babble", "--set", "babble.nope=1"], "unknown key babble.nope"),
    # Looking up at the ceiling, Nico never sees its hand: a config problem, said as such.
    (["babble", "--set", "babble.gaze.neck_pitch_deg=-30", "--set", "babble.gaze.eye_pitch_deg=-30",
      "--set", "babble.max_attempts_per_sample=5"], "not seen in 5 poses"),
    (["flap"], "flap"),
])
def test_bad_input_exits_2_with_one_line(capsys, in_tmp, args, expect):
    if "--config" not in args:
        args = [*args, "--config", str(CI_CONFIG)]
    if args[0] == "flap":
        args = ["flap"]
    _assert_refused(capsys, in_tmp, *args, expect=expect)


def test_malformed_yaml_exits_2(capsys, in_tmp):
    (in_tmp / "bad.yaml").write_text("babble: {samples: [\n")
    _assert_refused(capsys, in_tmp, "babble", "--config", "bad.yaml", expect="bad.yaml: malformed YAML")


def test_babble_ranges_outside_the_limits_are_refused(capsys, in_tmp):
    _assert_refused(capsys, in_tmp, "babble", "--config", str(CI_CONFIG),
                    "--set", "babble.joint_ranges.elbow_flexion_deg=[-10, 90]",
                    expect="babble.joint_ranges.elbow_flexion_deg")


def test_help_lists_every_stage(capsys):
    code, out, _ = _run(capsys, "--help")
    assert code == 0
    for built in ("babble", "train-reach", "point", "reach-curve", "collect-headpose", "train-rbfn",
                  "evaluate", "render"):
        assert built in out


def test_the_command_line_imports_no_heavy_library_until_a_command_runs():
    """``jattn --help`` reads the registry and the artifact kinds, and imports none of numpy,
    PyYAML, PyBullet, OpenCV, matplotlib, SciPy or scikit-learn (docs/design.md §7)."""
    import subprocess
    import sys

    code = ("import sys, jattn.cli; print(sorted(m for m in ('numpy', 'yaml', 'pybullet', 'cv2', 'matplotlib', "
            "'scipy', 'sklearn') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and done.stdout.strip() == "[]", done.stdout + done.stderr


def test_babble_end_to_end_on_the_ci_config(capsys, in_tmp):
    code, out, err = _run(capsys, "babble", "--config", str(CI_CONFIG), "--quiet")
    assert code == 0, err
    artifact = BABBLE.load(in_tmp / "runs" / "ci")
    samples = yaml.safe_load(CI_CONFIG.read_text())["babble"]["samples"]
    assert artifact.arrays["joint_angles"].shape == (samples, 6)
    assert artifact.arrays["hand_position"].shape == (samples, 3)
    error_mm = np.linalg.norm(artifact.arrays["hand_position"] - artifact.arrays["true_hand_position"],
                              axis=1) * 1000
    assert artifact.metrics["hand_error_mm_median"] == pytest.approx(np.median(error_mm))
    assert artifact.metrics["hand_error_mm_median"] <= 5.0
    assert 0.0 <= artifact.metrics["unseen_rate"] < 1.0
    assert artifact.meta["config"]["babble"]["samples"] == samples


def test_same_seed_same_bytes_other_seed_other_bytes(capsys, in_tmp):
    def babble(run, seed):
        code, _, err = _run(capsys, "babble", "--config", str(CI_CONFIG), "--samples", "4",
                            "--seed", str(seed), "--run", run, "--quiet")
        assert code == 0, err
        return (in_tmp / "runs" / run / "babble.npz").read_bytes()

    first = babble("a", 3)
    assert babble("b", 3) == first
    assert babble("c", 4) != first


def test_render_writes_the_figures(capsys, in_tmp):
    code, out, err = _run(capsys, "render", "--config", str(CI_CONFIG))
    assert code == 0, err
    for name in ("observer.png", "left_eye.png", "right_eye.png", "eyes_perceived.png",
                 "nico_preview.png"):
        path = in_tmp / "runs" / "ci" / "figures" / name
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
