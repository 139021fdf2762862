"""What a run may be called: one rule for the config loader, the command line, sweeps and make.

Standard library only: ``jattn.make.run_name`` checks a name before the environment exists.
"""

from __future__ import annotations

import re

DEFAULT_RUN = "default"  # run.name when a config chain names none
_PLAIN = r"[A-Za-z0-9_-][A-Za-z0-9._-]*"
RUN_NAME = re.compile(rf"{_PLAIN}(/{_PLAIN})?")
RUN_NAME_RULE = (
    "a run is one plain folder name under runs/ (letters, digits, '-', '_' and '.', "
    "not starting with '.'), or a sweep's point: SWEEP/POINT"
)
