import re

import pytest

from jattn.config import load_config
from jattn.core.errors import InputError
from tests.conftest import CI_CONFIG, DEFAULT_CONFIG


def test_shipped_configs_load():
    default = load_config(DEFAULT_CONFIG)
    assert default.babble.samples == 120  # the paper's babbling budget
    assert set(default.world.toys) == {"LL", "M", "RR", "L", "R", "B"}
    assert load_config(CI_CONFIG).run.name == "ci"


def test_overrides_seed_and_run():
    config = load_config(DEFAULT_CONFIG, overrides=["babble.samples=7", "world.camera.vfov_deg=60"],
                         seed=11, run="mine")
    assert (config.babble.samples, config.world.camera.vfov_deg) == (7, 60.0)
    assert (config.run.seed, config.run.name) == (11, "mine")


def _write(tmp_path, text):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(("text", "expected"), [
    ("babble: {sampels: 3}", "unknown key babble.sampels"),
    ("babble: {samples: many}", "babble.samples must be int"),
    ("babble: {samples: 2.5}", "babble.samples must be int"),
    ("babble: {samples: 0}", "babble.samples must be >= 1"),
    ("world: {camera: {vfov_deg: 200}}", "world.camera.vfov_deg must be < 150"),
    ("world: {arm: middle}", "world.arm must be one of left, right"),
    ("world: {toys: {X: {animal: owl, x_m: 0, z_m: 0.5, rgb: [1, 0]}}}",
     "world.toys.X.rgb must have 3 items"),
    ("world: {toys: {X: {animal: owl, z_m: 0.5, rgb: [1, 0, 0]}}}", "missing key world.toys.X.x_m"),
    ("babble: [1, 2]", "babble must be a mapping"),
    ("forward_model: {families: [rbf, svm]}", "forward_model.families[1] must be one of rbf, rbf_ard, mlp"),
    ("forward_model: {families: []}", "forward_model.families must have at least 1 item"),
])
def test_bad_values_are_refused_with_file_and_key(tmp_path, text, expected):
    path = _write(tmp_path, text)
    with pytest.raises(InputError) as error:
        load_config(path)
    assert expected in str(error.value)
    assert str(path) in str(error.value)


def test_malformed_yaml_names_the_line(tmp_path):
    path = _write(tmp_path, "babble:\n  samples: [1\n")
    with pytest.raises(InputError, match=r"malformed YAML at line"):
        load_config(path)


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_config(tmp_path / "nope.yaml")


@pytest.mark.parametrize(("override", "expected"), [
    ("babble.samples", "expected dotted.key=value"),
    ("babble.bogus=3", "unknown key babble.bogus"),
    ("babble.samples=-5", "babble.samples must be >= 1"),
    ("run.seed.x=1", "run.seed is not a section"),
])
def test_bad_overrides(override, expected):
    with pytest.raises(InputError, match=expected):
        load_config(DEFAULT_CONFIG, overrides=[override])


def test_extends_merges_section_by_section(tmp_path):
    (tmp_path / "base.yaml").write_text(f"extends: {DEFAULT_CONFIG}\n"
                                        "babble: {samples: 9, max_attempts_per_sample: 4}\n")
    child = _write(tmp_path, "extends: base.yaml\nbabble: {samples: 3}\n")
    config = load_config(child)
    assert (config.babble.samples, config.babble.max_attempts_per_sample) == (3, 4)


def test_ci_config_is_the_default_experiment_reduced():
    default, ci = load_config(DEFAULT_CONFIG), load_config(CI_CONFIG)
    assert ci.world == default.world and ci.babble.gaze == default.babble.gaze
    assert ci.babble.samples < default.babble.samples


def test_extends_loops_and_missing_bases_are_refused(tmp_path):
    (tmp_path / "a.yaml").write_text("extends: b.yaml\n")
    (tmp_path / "b.yaml").write_text("extends: a.yaml\n")
    with pytest.raises(InputError, match="extends itself"):
        load_config(tmp_path / "a.yaml")
    child = _write(tmp_path, "extends: nowhere.yaml\n")
    with pytest.raises(InputError, match=r"nowhere.yaml not found \(extended by"):
        load_config(child)


@pytest.mark.parametrize("override", ["world.toys={}", "world.camera.near_m=5"])
def test_keys_that_only_make_sense_together_are_checked_together(tmp_path, override):
    with pytest.raises(InputError) as error:
        load_config(DEFAULT_CONFIG, overrides=[override])
    message = str(error.value)
    assert str(DEFAULT_CONFIG) in message
    if "near_m" in override:
        assert "world.camera.near_m (5) must be below world.camera.far_m (3)" in message
    else:
        assert "world.toys is empty" in message


@pytest.mark.parametrize(("override", "expect"), [
    ("caregiver.population.latency_mean_s={M: 1.0, P: 1.0}",
     "caregiver.population.latency_mean_s needs a value for each style M, P and L (missing L)"),
    ("caregiver.population.dwell_range_s={M: [3, 2], P: [1, 2], L: [1, 2]}",
     "caregiver.population.dwell_range_s.M must be a pair [low, high] with 0 < low <= high, got [3.0, 2.0]"),
])
def test_the_population_needs_every_style(override, expect):
    with pytest.raises(InputError, match=re.escape(expect)):
        load_config(DEFAULT_CONFIG, overrides=[override])


@pytest.mark.parametrize("name", ["../../x", "a/b/c", "a/../b", ".hidden", "a/.b", "", "x y", "/abs", "a/"])
def test_a_run_name_is_one_plain_folder_name(tmp_path, name):
    with pytest.raises(InputError, match=r"--run .*one plain folder name under runs/"):
        load_config(DEFAULT_CONFIG, run=name)
    path = _write(tmp_path, f"extends: {DEFAULT_CONFIG}\nrun:\n  name: '{name}'\n")
    with pytest.raises(InputError, match=r"run.name .*one plain folder name"):
        load_config(path)


def test_plain_run_names_are_fine():
    for name in ("default", "delay3", "ci-2", "seed_7.b", "seeds/seed-3"):  # the last: a sweep point
        assert load_config(DEFAULT_CONFIG, run=name).run.name == name


def _float_keys(section, where=""):
    """Every float key of a built config (a list's first item for lists), as (key, override value)."""
    import dataclasses

    items = ({f.name: getattr(section, f.name) for f in dataclasses.fields(section)}
             if dataclasses.is_dataclass(section) else section)
    for name, value in items.items():
        key = f"{where}.{name}" if where else name
        if dataclasses.is_dataclass(value) or isinstance(value, dict):
            yield from _float_keys(value, key)
        elif isinstance(value, float):
            yield key, "{}"
        elif isinstance(value, tuple) and value and all(isinstance(v, float) for v in value):
            yield key, "[{}" + ", 0.5" * (len(value) - 1) + "]"


def test_every_float_key_refuses_infinity_as_nan():
    keys = list(_float_keys(load_config(DEFAULT_CONFIG)))
    assert len(keys) > 100 and ("world.toys.LL.x_m", "{}") in keys
    assert ("caregiver.population.dwell_range_s.M", "[{}, 0.5]") in keys
    for key, value in keys:
        for bad, shown in ((".inf", "inf"), ("-.inf", "-inf"), (".nan", "NaN")):
            with pytest.raises(InputError) as error:
                load_config(DEFAULT_CONFIG, overrides=[f"{key}={value.format(bad)}"])
            assert f" must be a finite number, got {shown}" in str(error.value), (key, str(error.value))


def test_no_default_or_shipped_config_uses_a_number_that_is_not_finite():
    import contextlib
    import dataclasses
    import math

    import yaml

    def numbers(node):
        if isinstance(node, dict):
            for item in node.values():
                yield from numbers(item)
        elif isinstance(node, (list, tuple)):
            for item in node:
                yield from numbers(item)
        elif isinstance(node, float):
            yield node
        elif isinstance(node, str) and "=" in node:  # a sweep's override
            with contextlib.suppress(yaml.YAMLError):
                yield from numbers(yaml.safe_load(node.partition("=")[2]))

    files = sorted(DEFAULT_CONFIG.parent.glob("*.yaml")) + sorted(DEFAULT_CONFIG.parent.glob("sweeps/*.yaml"))
    assert len(files) >= 5
    for path in files:
        assert all(math.isfinite(v) for v in numbers(yaml.safe_load(path.read_text()))), path
    from jattn.config import Config

    for config in (Config(), load_config(DEFAULT_CONFIG)):  # the schema's defaults, and default.yaml's
        values = list(numbers(dataclasses.asdict(config)))
        assert len(values) > 100 and all(math.isfinite(v) for v in values)


@pytest.mark.parametrize(("override", "expect"), [
    ("babble.extended_share=1" + "0" * 400, "babble.extended_share must be a finite number, got an integer "
                                            "of 401 digits"),
    (f"run.seed={2**63}", f"run.seed must be <= {2**63 - 1}, got {2**63}"),
    (f"learners.reinforcement_session_steps={10**30}",
     f"learners.reinforcement_session_steps must be <= {2**63 - 1}, got an integer of 31 digits"),
    (f"tuning.seeds=[{2**64}]", "tuning.seeds[0] must be <="),
    (f"babble.samples={10**30}", "babble.samples must be <= 100000"),  # its own bound first
])
def test_integers_beyond_a_float_or_int64_are_refused(override, expect):
    with pytest.raises(InputError, match=re.escape(expect)):
        load_config(DEFAULT_CONFIG, overrides=[override])


def test_the_largest_int64_is_a_seed():
    assert load_config(DEFAULT_CONFIG, seed=2**63 - 1).run.seed == 2**63 - 1
    with pytest.raises(InputError, match=r"run.seed must be <= 9223372036854775807"):
        load_config(DEFAULT_CONFIG, seed=2**63)


@pytest.mark.parametrize("text", ["", "\n", "# a comment only\n"])
def test_an_empty_config_file_is_said_to_be_empty(tmp_path, text):
    path = _write(tmp_path, text)
    with pytest.raises(InputError, match=re.escape(f"{path} is empty: a config needs sections; start from "
                                                   "`extends: default.yaml`")):
        load_config(path)


def test_a_config_without_toys_but_with_content_says_the_toys_are_missing(tmp_path):
    with pytest.raises(InputError, match="world.toys is empty"):
        load_config(_write(tmp_path, "babble: {samples: 3}\n"))


def test_a_folder_is_not_a_config(tmp_path):
    with pytest.raises(InputError, match=re.escape(f"--config {tmp_path} is a folder; pass a config file")):
        load_config(tmp_path)
    (tmp_path / "sub").mkdir()
    child = _write(tmp_path, "extends: sub\n")
    with pytest.raises(InputError, match=re.escape(f"extends {tmp_path / 'sub'}, a folder; name a config")):
        load_config(child)


def test_a_config_with_a_byte_order_mark_loads(tmp_path):
    path = tmp_path / "bom.yaml"
    path.write_bytes(b"\xef\xbb\xbf" + f"extends: {DEFAULT_CONFIG}\nbabble: {{samples: 3}}\n".encode())
    assert load_config(path).babble.samples == 3


def test_an_unreadable_config_is_one_line(tmp_path, monkeypatch):
    from pathlib import Path

    path = _write(tmp_path, "babble: {samples: 3}\n")

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(Path, "read_text", refuse)
    with pytest.raises(InputError, match=re.escape(f"{path}: cannot read it (Permission denied)")):
        load_config(path)


@pytest.mark.parametrize(("overrides", "options", "expect"), [
    # The user's --set is named, not the override the stage option became.
    (["babble=5"], [("--samples 3", "babble.samples=3")],
     "--set 'babble=5': babble is a section; set one of its keys, e.g. babble.samples=..."),
    (["collect=[1]"], [("--delay 2.0", "collect.extraction=fixed")],
     "--set 'collect=[1]': collect is a section; set one of its keys, e.g. collect.samples_per_subject=..."),
    (["caregiver.subjects=3"], [], "--set 'caregiver.subjects=3': caregiver.subjects is a section; set one of "
                                   "its keys, e.g. caregiver.subjects.NAME=..."),
    # An option's own value is said of the option.
    ([], [("--samples 200000", "babble.samples=200000")],
     "--samples 200000: babble.samples must be <= 100000, got 200000"),
])
def test_an_override_problem_names_what_the_user_typed(overrides, options, expect):
    with pytest.raises(InputError) as error:
        load_config(DEFAULT_CONFIG, overrides=overrides, option_overrides=options)
    assert str(error.value) == expect


def test_option_overrides_apply_after_the_sets():
    config = load_config(DEFAULT_CONFIG, overrides=["babble.samples=5", "world.toys={}",
                                                    "world.toys.A={animal: owl, x_m: 0, z_m: 0.5, "
                                                    "rgb: [1, 0, 0]}"],
                         option_overrides=[("--samples 3", "babble.samples=3")])
    assert config.babble.samples == 3 and list(config.world.toys) == ["A"]
