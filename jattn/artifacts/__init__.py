"""Artifacts: versioned, self-describing stage outputs, ``<run>/<name>.npz`` + ``<name>.yaml``.

- ``kinds``: every kind of artifact declared once (name, schema, writer, sections, upstream);
  it needs no numpy, so the command line reads it for its help;
- ``store``: writing an artifact whole or not at all, loading it checked;
- ``digests`` and ``provenance``: what its bytes and its header are made of;
- ``run_folder``: locks and checks of a run folder;
- ``headpose``, ``pointing``, ``rbfn``, ``headpose_csv``: reading particular kinds.
"""
