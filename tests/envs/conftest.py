"""The environments need Nico's forward model: the ci pipeline's run, shared with the stage tests."""

from tests.stages.conftest import run_dir  # noqa: F401  (read only)
