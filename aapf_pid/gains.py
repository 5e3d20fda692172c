"""The gains of the AAPF nonlinear PID and the ``x_form`` switch.

Symbols follow the paper (Kownacki & Ambroziak, Sensors 2022, Table 1); names follow
``docs/equations.md``. Units, with ``r`` in metres and ``V_L`` in m/s:

- ``alpha`` [1/m^2]: slope of the deceleration branch of ``P_x`` (eq. 2); in the ``printed``
  form also the factor of ``V_L`` in the numerator (then dimensionless there).
- ``beta`` [1/(m s)]: slope of the acceleration branch, ``P_x = alpha V_L + beta r^2``.
- ``gamma`` [1/(m s)]: heading and pitch rate of the field, ``P_y = gamma sgn(e_y) e_y^2``.
- ``epsilon`` [s]: turn feed-forward, the field is rotated by ``epsilon * psi_L_dot`` (eq. 3).
- ``delta_ix1``, ``delta_ix2``: integral gains inside the x slope, deceleration / acceleration
  zone (eq. 7, 13); ``delta_iy``, ``delta_iz`` [1/s]: additive integral gains (eq. 9).
- ``delta_dx1``, ``delta_dx2``: derivative gains inside the x slope (eq. 13);
  ``delta_dy``, ``delta_dz`` [dimensionless]: additive derivative gains (eq. 14, 15).

Defaults: ``alpha = beta = 10``, ``gamma = 1``, ``epsilon = 0.3`` are the paper's constant
parameters of Figure 9 with Table 2 row P (1b); every ``delta`` is 0, so the default
controller is the plain AAPF (the nonlinear P).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from numbers import Real
from typing import Any

X_FORMS = ("printed", "normalized")
"""Readings of the x numerator: ``printed`` keeps ``alpha * V_L`` (eq. 2, 7, 13 as printed),
``normalized`` drops the ``alpha`` so the speed at zero error is ``V_L`` (equations.md)."""


def check_x_form(x_form: Any) -> str:
    """Return ``x_form`` if it is one of :data:`X_FORMS`, else raise ``ValueError`` naming it."""
    if not isinstance(x_form, str) or x_form not in X_FORMS:
        raise ValueError(f"x_form must be one of {X_FORMS}, got {x_form!r}")
    return x_form


@dataclass(frozen=True, slots=True, kw_only=True)
class Gains:
    """Gains of the AAPF nonlinear PID; every value finite and >= 0 (see module docstring).

    Validated on construction: a negative, non-finite or non-numeric gain raises
    ``ValueError`` naming the gain and the value. Values are stored as ``float``.
    """

    alpha: float = 10.0
    beta: float = 10.0
    gamma: float = 1.0
    epsilon: float = 0.3
    delta_ix1: float = 0.0
    delta_ix2: float = 0.0
    delta_iy: float = 0.0
    delta_iz: float = 0.0
    delta_dx1: float = 0.0
    delta_dx2: float = 0.0
    delta_dy: float = 0.0
    delta_dz: float = 0.0

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, Real):
                raise ValueError(f"Gains.{f.name} must be a finite real number >= 0, got {value!r}")
            as_float = float(value)
            if not (math.isfinite(as_float) and as_float >= 0.0):
                raise ValueError(f"Gains.{f.name} must be finite and >= 0, got {value!r}")
            object.__setattr__(self, f.name, as_float)

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """The gain names in declaration order (the scenario files use the same keys)."""
        return tuple(f.name for f in fields(cls))

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> Gains:
        """Build from a mapping of gain name to value; an unknown name raises ``ValueError``."""
        names = cls.field_names()
        for key in values:
            if key not in names:
                raise ValueError(f"unknown gain {key!r}; expected some of {names}")
        return cls(**values)

    def as_dict(self) -> dict[str, float]:
        """The gains as a flat ``{name: value}`` dict, in declaration order."""
        return {name: getattr(self, name) for name in self.field_names()}
