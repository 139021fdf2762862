"""Artifacts: versioned, self-describing stage outputs, ``<run>/<name>.npz`` + ``<name>.yaml``.

- ``kinds``: every kind of artifact declared once (name, schema, writer, sections, upstream);
- ``store``: writing an artifact whole or not at all, loading it checked;
- ``digests`` and ``provenance``: what its bytes and its header are made of;
- ``run_folder``: locks and checks of a run folder;
- ``headpose``, ``pointing``, ``rbfn``, ``headpose_csv``: reading particular kinds.

The names most callers need are importable from here.
"""

from jattn.artifacts.digests import config_digest, npz_bytes, sha256_bytes, sha256_file
from jattn.artifacts.provenance import git_state, library_versions
from jattn.artifacts.store import (
    Artifact,
    atomic_write_bytes,
    commit_files,
    link_artifact,
    link_file,
    load_artifact,
    read_header,
    write_artifact,
)

__all__ = ["Artifact", "atomic_write_bytes", "commit_files", "config_digest", "git_state", "library_versions",
           "link_artifact", "link_file", "load_artifact", "npz_bytes", "read_header", "sha256_bytes",
           "sha256_file", "write_artifact"]
