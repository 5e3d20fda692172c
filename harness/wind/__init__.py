"""The environment's wind: one model per module, declared to :mod:`.registry`, each given one
:class:`~harness.wind.base.WindState` per step and answering the air's velocity in NED.

The registry names the built-ins (``one_minus_cosine``, the paper's gust, also behind the
scenario's ``gusts:`` list; ``steady``, ``step``, ``shear``) and imports each module the first
time its type is looked up; any other module of this package and any installed plugin
(entry-point group ``aapf_harness.wind``) is imported the first time a lookup misses or every
type is listed. A new model is one module that calls
:func:`register_wind` (docs/architecture.md).
"""

from harness.wind.base import CALM, Calm, Wind, WindModel, WindState, WindSum, combined, from_compass
from harness.wind.registry import (
    DEFAULT_WIND,
    WindConfig,
    WindSpec,
    build_wind,
    parse_wind,
    register_wind,
    registered_wind,
    unregister_wind,
    wind_spec,
    wind_types,
)

__all__ = [
    "CALM", "DEFAULT_WIND", "Calm", "Wind", "WindConfig", "WindModel", "WindSpec", "WindState", "WindSum",
    "build_wind", "combined", "from_compass", "parse_wind", "register_wind", "registered_wind",
    "unregister_wind", "wind_spec", "wind_types",
]
