"""The build's tools: what make runs around the stages, never part of an experiment.

- ``run_name``: a config's ``run.name``, read with the standard library only (make names the
  run folder with it before the virtual environment exists);
- ``stamps``: a file per config section, rewritten only when the section changes;
- ``sources``: the code files a rule runs, found from the imports;
- ``rules``: ``stages.mk``, the per-stage and per-figure rules, from the registry.
"""
