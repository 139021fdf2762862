"""Documentation tooling: writes ``docs/measurements.md`` and the README's generated blocks from
the artifacts, the sweeps and the committed benchmark results (``python -m jattn.docs.measurements``,
``make measurements``). It is not part of any stage and not the experiment: it formats what the
stages and benchmarks recorded, and nothing in ``jattn`` imports it."""
