"""Per-section config stamps for the Makefile: ``python -m jattn.sections CONFIG RUN_DIR``.

Writes ``RUN_DIR/.config/<section>.yaml`` for every top-level config section (the
resolved values, after ``extends:``), rewriting a file only when its section changed.
Make targets depend on the stamps of the sections their stage reads, so editing one
section reruns only the stages downstream of it.
"""

from __future__ import annotations

import dataclasses
import json
import sys
from pathlib import Path

import yaml

from jattn.artifacts import atomic_write_bytes
from jattn.config import Config, load_config
from jattn.core.errors import InputError


def stamp(config_path: Path, run_dir: Path) -> list[Path]:
    """Write the changed section stamps; return the paths written."""
    config = load_config(config_path)
    folder = run_dir / ".config"
    written = []
    for field in dataclasses.fields(Config):
        plain = json.loads(json.dumps(config.section(field.name)))  # tuples -> lists
        text = yaml.safe_dump(plain, sort_keys=True).encode()
        path = folder / f"{field.name}.yaml"
        if not path.is_file() or path.read_bytes() != text:
            atomic_write_bytes(path, text)
            written.append(path)
    return written


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: python -m jattn.sections CONFIG RUN_DIR", file=sys.stderr)
        return 2
    try:
        stamp(Path(argv[0]), Path(argv[1]))
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
