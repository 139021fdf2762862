"""Nico's body is stored as a robot folder (jattn/world/nico/): the URDF there is what model.py
generates for the default hand markers, so the file a reader opens is the body the scene loads."""

from pathlib import Path

from jattn.world.nico import model

STORED = Path(model.__file__).with_name("nico.urdf")


def test_the_stored_urdf_is_what_the_model_generates():
    assert STORED.read_text(encoding="utf-8") == model.urdf_text(), (
        "jattn/world/nico/nico.urdf is stale: rewrite it with `python -c \"from jattn.world.nico import "
        "model; print(model.urdf_text(), end='')\" > jattn/world/nico/nico.urdf`")
