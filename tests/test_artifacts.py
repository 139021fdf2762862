import os
import stat

import numpy as np
import pytest
import yaml

from jattn.artifacts.digests import npz_bytes, sha256_file
from jattn.artifacts.headpose import network_input, ray_point
from jattn.artifacts.store import atomic_write_bytes, load_artifact, write_artifact
from jattn.core.errors import InputError


def _write(run_dir, name="babble", inputs=None, value=1.0):
    arrays = {"joint_angles": np.full((3, 6), value), "attempts": np.arange(3)}
    return write_artifact(run_dir, name, arrays, schema=f"jattn.{name}/1", seed=7,
                          config={"babble": {"samples": 3}}, metrics={"samples": 3},
                          inputs=inputs)


def test_round_trip_and_provenance(tmp_path):
    _write(tmp_path)
    artifact = load_artifact(tmp_path, "babble", "jattn.babble/1")
    np.testing.assert_array_equal(artifact.arrays["joint_angles"], np.ones((3, 6)))
    for key in ("schema", "jattn_version", "created_utc", "git", "versions", "seed", "config",
                "config_sha256", "inputs", "npz_sha256", "metrics"):
        assert key in artifact.meta
    import numpy
    import scipy

    versions = artifact.meta["versions"]
    assert versions["numpy"] == numpy.__version__ and versions["scipy"] == scipy.__version__
    assert set(versions) == {"python", "numpy", "scipy", "scikit-learn", "pybullet", "opencv-python-headless"}
    assert all(versions.values()), versions
    assert artifact.metrics == {"samples": 3}
    assert not list(tmp_path.glob(".*.tmp")), "temporary files must not be left behind"


def test_npz_bytes_depend_on_data_only():
    arrays = {"a": np.arange(4.0), "b": np.eye(2)}
    assert npz_bytes(arrays) == npz_bytes(dict(reversed(arrays.items())))
    assert npz_bytes(arrays) != npz_bytes({"a": np.arange(4.0) + 1, "b": np.eye(2)})


def test_missing_is_refused(tmp_path):
    with pytest.raises(InputError, match=r"babble.npz not found; run `jattn babble` first"):
        load_artifact(tmp_path, "babble", "jattn.babble/1", rerun="jattn babble")


def test_corrupt_npz_is_refused(tmp_path):
    path = _write(tmp_path)
    data = bytearray(path.read_bytes())
    data[-10] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(InputError, match="corrupt"):
        load_artifact(tmp_path, "babble", "jattn.babble/1", rerun="jattn babble")


def test_unknown_schema_major_is_refused(tmp_path):
    _write(tmp_path)
    header = tmp_path / "babble.yaml"
    meta = yaml.safe_load(header.read_text())
    meta["schema"] = "jattn.babble/2"
    header.write_text(yaml.safe_dump(meta))
    with pytest.raises(InputError, match="schema jattn.babble/2, this jattn reads jattn.babble/1"):
        load_artifact(tmp_path, "babble", "jattn.babble/1", rerun="jattn babble")


def test_wrong_schema_name_and_broken_header_are_refused(tmp_path):
    _write(tmp_path)
    with pytest.raises(InputError, match="expected jattn.pointing/1"):
        load_artifact(tmp_path, "babble", "jattn.pointing/1")
    (tmp_path / "babble.yaml").write_text("schema: [unclosed\n")
    with pytest.raises(InputError, match="not valid YAML"):
        load_artifact(tmp_path, "babble", "jattn.babble/1", rerun="jattn babble")


def test_stale_input_is_refused(tmp_path):
    upstream = _write(tmp_path)
    _write(tmp_path, name="reach_model", inputs={"babble": sha256_file(upstream)})
    load_artifact(tmp_path, "reach_model", "jattn.reach_model/1")  # fresh: fine
    _write(tmp_path, value=2.0)  # babble rerun with other data
    with pytest.raises(InputError, match=r"stale: babble.npz changed.*rerun `jattn train-reach`"):
        load_artifact(tmp_path, "reach_model", "jattn.reach_model/1", rerun="jattn train-reach")


def test_artifact_made_with_another_config_section_is_stale(tmp_path):
    _write(tmp_path)
    load_artifact(tmp_path, "babble", "jattn.babble/1", config={"babble": {"samples": 3}})
    with pytest.raises(InputError, match="another `babble` config section"):
        load_artifact(tmp_path, "babble", "jattn.babble/1", config={"babble": {"samples": 4}})


def test_written_files_follow_the_umask_not_the_temporary_files_0600(tmp_path):
    old = os.umask(0o022)
    try:
        path = _write(tmp_path)
        figure = tmp_path / "figures" / "f.png"
        atomic_write_bytes(figure, b"png")
        os.umask(0o077)
        private = _write(tmp_path / "private")
    finally:
        os.umask(old)
    for written in (path, path.with_suffix(".yaml"), figure):
        assert stat.S_IMODE(written.stat().st_mode) == 0o644, written
    assert stat.S_IMODE(private.stat().st_mode) == 0o600


def test_the_ray_input_is_where_her_gaze_meets_the_toys_plane():
    origin = np.array([[0.0, -0.2, 1.0], [0.1, -0.2, 1.0], [0.0, -0.2, 1.0]])
    toward = np.array([[0.0, 0.2, 0.5], [0.2, 0.2, 0.35], [0.0, 0.2, 0.5]])  # the last looks up: nowhere
    direction = (toward - origin) / np.linalg.norm(toward - origin, axis=1, keepdims=True)
    direction[2] *= -1
    arrays = {"head_pose": direction, "gaze_pose": direction, "gaze_origin_m": origin,
              "toy_perceived_m": np.array([[0.0, 0.2, 0.4], [0.1, 0.2, 0.6]])}
    point = network_input(arrays, "ray")
    np.testing.assert_allclose(point[:2], toward[:2], atol=1e-12)
    assert np.all(np.isnan(point[2]))
    np.testing.assert_array_equal(network_input(arrays, "head+eyes"), direction)
    np.testing.assert_allclose(ray_point(origin[:1], direction[:1], 0.2), toward[:1], atol=1e-12)


def test_the_gaze_inputs_need_a_collection_that_read_her_eyes():
    with pytest.raises(InputError, match="eyes.read: true"):
        network_input({"head_pose": np.zeros((1, 3))}, "ray")
