"""Typed configuration: YAML files -> frozen dataclasses, validated with key paths.

A config file has one section per concern (``run``, ``world``, ``babble``…).
Loading refuses unknown keys, wrong types and out-of-range values with an
``InputError`` naming the file and the dotted key. ``--set a.b=value``
overrides are applied to the raw mapping before validation, so they are
checked exactly like file values.

The modules: ``fields`` (``bounded``, the field with bounds, and ``INT64``), the sections
by what they configure (``world``, ``caregiver``, ``eyes``, ``reaching``, ``attention``), ``schema``
(``Config`` and the checks across keys) and ``loader`` (``load_config``). Every name is
importable from here.
"""

from jattn.config.attention import (
    ActiveConfig,
    ChoiceConfig,
    CollectConfig,
    EvaluateConfig,
    LearnersConfig,
    RbfnConfig,
    TunedConfig,
    TuningConfig,
)
from jattn.config.caregiver import CaregiverConfig, PopulationConfig, SubjectConfig
from jattn.config.eyes import EyesConfig, FoveaConfig
from jattn.config.fields import INT64, bounded
from jattn.config.loader import load_config
from jattn.config.reaching import (
    BabbleConfig,
    BabbleRangesConfig,
    ControllerConfig,
    CurveConfig,
    ForwardModelConfig,
    PointConfig,
)
from jattn.config.schema import Config, check_together
from jattn.config.world import (
    CameraConfig,
    GazeConfig,
    HandMarkerConfig,
    RenderConfig,
    RunConfig,
    TableConfig,
    ToyConfig,
    WorldConfig,
)
from jattn.core.names import RUN_NAME, RUN_NAME_RULE

__all__ = [
    "INT64", "RUN_NAME", "RUN_NAME_RULE",
    "ActiveConfig", "BabbleConfig", "BabbleRangesConfig", "CameraConfig", "CaregiverConfig", "ChoiceConfig",
    "CollectConfig", "Config", "ControllerConfig", "CurveConfig", "EvaluateConfig", "EyesConfig", "FoveaConfig",
    "ForwardModelConfig",
    "GazeConfig", "HandMarkerConfig", "LearnersConfig", "PointConfig", "PopulationConfig", "RbfnConfig",
    "RenderConfig", "RunConfig", "SubjectConfig", "TableConfig", "ToyConfig", "TunedConfig", "TuningConfig",
    "WorldConfig",
    "bounded", "check_together", "load_config",
]
