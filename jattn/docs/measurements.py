"""``docs/measurements.md``: every measured figure the README and the docs cite, in one place,
made from the artifacts (``make measurements``) and never typed.

    python -m jattn.docs.measurements [--check]

Its sources are the default run's artifact headers and ``report.md`` (``runs/default/``), the
two sweeps around it (``runs/seeds/``, ``runs/caregiver/``) and the committed benchmark results
(``benchmarks/results/*.yaml``). The page ends with the sha256 of every source it read, and the
README's generated blocks (the set-up commands' times, the results, the make targets) are
rewritten between their markers from the same sources. ``--check`` (``make docs-check``) fails
when a source on this machine is not the one the page was made from: the page is older than
the artifacts. Nothing here
computes a result: it formats what the stages and benchmarks recorded.

The sources and ``--check`` are in ``jattn.docs.sources``, the page's sections in
``jattn.docs.sections``, the README's blocks in ``jattn.docs.readme``.
"""

from __future__ import annotations

import sys
from pathlib import Path

from jattn.docs.readme import rewrite
from jattn.docs.sections import page
from jattn.docs.sources import PAGE, README, ROOT, Sources, check

__all__ = ["check", "main", "write"]


def write(root: Path = ROOT) -> list[Path]:
    """Write the page and the README's blocks from the sources under ``root``."""
    sources = Sources(root)
    (root / PAGE).write_text(page(sources))
    readme = root / README
    readme.write_text(rewrite(readme.read_text(), sources))
    return [root / PAGE, readme]


def main(argv: list[str]) -> int:
    if argv not in ([], ["--check"]):
        print("usage: python -m jattn.docs.measurements [--check]", file=sys.stderr)
        return 2
    if argv == ["--check"]:
        problems = check()
        for problem in problems:
            print(f"error: {problem}; run `make measurements`", file=sys.stderr)
        return 1 if problems else 0
    for path in write():
        print(f"wrote {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
