"""Scenario files: YAML parsed once into frozen, validated objects.

Every key carries its unit (``duration_s``, ``amplitude_mps``, ``course_deg``); degrees
appear only here, at the edge, and are converted by the consumers. Unknown keys, wrong
types and impossible values raise :class:`ScenarioError` with a one-line message naming
the field (by its dotted path) and the offending value.
"""

from __future__ import annotations

import hashlib
import json
import math
from typing import Annotated, Any, ClassVar, Literal

from pydantic import (
    BeforeValidator,
    Field,
    SerializeAsAny,
    model_validator,
)

from harness.backends import BackendConfig, parse_backend
from harness.backends.jsbsim_spec import JSBSimConfig
from harness.backends.seeds import SEED_MAX  # JSBSim's generator has SEED_MAX + 1 distinct seeds
from harness.config import checks, flyable, speeds
from harness.config.formation import Follower, Formation
from harness.config.navigation import Navigation
from harness.config.segments import (  # noqa: F401  (the segment models, by their old address too)
    ClimbSegment,
    OrbitSegment,
    Segment,
    StraightSegment,
    TurnSegment,
    check_path,
)
from harness.controllers import AapfPidConfig, ControllerConfig, parse_controller
from harness.core.base import (
    ConfigError,
    ConfigModel as _Model,
    FieldError,
    FiniteFloat,
    Number,
    OmitAtDefault,
)
from harness.core.paths import PathName
from harness.metrics.keys import summary_keys
from harness.wind import WindConfig, parse_wind
from harness.wind.one_minus_cosine import GUST_DIRECTIONS, check_gust

_FieldError = FieldError  # the validators below raise it under its short name


class ScenarioError(ConfigError):
    """Bad scenario input; ``str()`` is one line naming the field and the value."""


# The ranges of the numeric fields (docs/limits.md): physically sensible for a small UAV,
# and bounded so that no value makes the work or the arithmetic blow up.
_Duration = Annotated[float, Number, Field(gt=0, le=checks.LONG_DURATION_S, allow_inf_nan=False)]
_Time = Annotated[float, Number, Field(ge=0, le=checks.LONG_DURATION_S, allow_inf_nan=False)]
_Speed = Annotated[float, Number, Field(ge=0, le=100, allow_inf_nan=False)]  # m/s
_Airspeed = Annotated[float, Number, Field(gt=0, le=100, allow_inf_nan=False)]  # m/s
_Position = Annotated[float, Number, Field(ge=-1e5, le=1e5, allow_inf_nan=False)]  # m, the local frame
_Offset = Annotated[float, Number, Field(ge=-1e4, le=1e4, allow_inf_nan=False)]  # m, from the point
_Angle = Annotated[float, Number, Field(ge=-720, le=720, allow_inf_nan=False)]  # deg, two turns either way
_Length = Annotated[float, Number, Field(gt=0, le=1e4, allow_inf_nan=False)]  # m


# --- leader (the tracked point) -------------------------------------------------------


class SpeedProfile(_Model):
    """The point's speed: a linear ramp from ``initial_mps`` to ``final_mps`` in ``ramp_s``."""

    initial_mps: _Speed = 15.0
    final_mps: _Speed = 15.0
    ramp_s: _Time = 0.0


class Leader(_Model):
    # virtual: the point flies the route exactly; aircraft: a JSBSim aircraft flies it with its
    # own autopilot (a formation's leader, harness/sim/formation.py). None: the scenario's aircraft.
    type: Literal["virtual", "aircraft"] = "virtual"
    aircraft: str | None = None
    north_m: _Position = 0.0
    east_m: _Position = 0.0
    alt_m: Annotated[float, Number, Field(gt=0, le=10000)] = 150.0
    course_deg: _Angle = 0.0
    speed: SpeedProfile = SpeedProfile()
    # straight, turn (by course rate or radius), climb, orbit (harness/config/segments.py);
    # after the last segment the point flies straight
    segments: Annotated[tuple[Segment, ...], Field(max_length=1000)] = ()

    @model_validator(mode="after")
    def _path(self) -> Leader:
        check_path(self)
        return self


# --- the follower ---------------------------------------------------------------------


class Uav(_Model):
    """Initial state of the UAV: its position relative to the point, in the point's axes."""

    along_track_m: _Offset = 0.0  # positive: ahead of the point
    cross_track_m: _Offset = 0.0  # positive: right of the point
    vertical_m: _Offset = 0.0  # positive: above the point
    heading_offset_deg: _Angle = 0.0  # from the point's course
    airspeed_mps: _Airspeed = 15.0


# --- environment ----------------------------------------------------------------------

class Gust(_Model):
    """A MIL-F-8785C discrete gust, 1-cosine shape, over ``length_m`` flown into it.

    ``direction`` is relative to the point's course at the gust's start (frozen, as a gust
    is fixed in the air mass), or ``direction_ned`` gives the direction the air moves,
    normalised, in north-east-down.
    """

    direction: Literal[GUST_DIRECTIONS] | None = None  # type: ignore[valid-type]
    direction_ned: tuple[FiniteFloat, FiniteFloat, FiniteFloat] | None = None
    amplitude_mps: Annotated[float, Number, Field(ge=0, le=50, allow_inf_nan=False)]
    length_m: _Length = 30.0
    start_s: _Time
    reverse_s: _Time | None = None

    @model_validator(mode="after")
    def _check(self) -> Gust:
        check_gust(self)
        return self


class Turbulence(_Model):
    kind: Literal["none", "milspec", "tustin"] = "none"
    windspeed_20ft_mps: _Speed = 0.0
    severity: Annotated[int, Number, Field(ge=0, le=7)] = 0


class Limits(_Model):
    roll_deg: Annotated[float, Number, Field(gt=0, le=80)] = 30.0
    pitch_deg: Annotated[float, Number, Field(gt=0, le=45)] = 15.0
    airspeed_min_mps: _Airspeed = 10.0
    airspeed_max_mps: _Airspeed = 20.0

    @model_validator(mode="after")
    def _order(self) -> Limits:
        if self.airspeed_min_mps >= self.airspeed_max_mps:
            raise _FieldError(
                "airspeed_min_mps", self.airspeed_min_mps, f"must be below airspeed_max_mps ({self.airspeed_max_mps:g})"
            )
        return self


class Autopilot(_Model):
    """How the outer loop's setpoints enter the autopilot channels.

    ``pitch_offset``: eq. 17 gives the elevation of the commanded velocity vector, while
    the pitch hold holds pitch attitude, which in level flight is the trim angle of
    attack (about 6.6 deg for the Zagi at 15 m/s). ``trim`` (default) adds the trimmed
    pitch attitude to eq. 17, so level flight at the trim speed needs no vertical error;
    ``none`` feeds eq. 17 as printed, and the z terms must hold an error that makes up
    the trim attitude (docs/controller.md, choices).

    ``tuning``: autopilot properties written after the trim, before the first step, e.g.
    ``{aapf/roll-cmd-rate-limit-radps: 3.2}``; only those the aircraft's declaration lists as
    tunable (``aircraft/<name>/aircraft.yaml``), inside their ranges, in their units.
    """

    pitch_offset: Literal["trim", "none"] = "trim"
    tuning: dict[str, FiniteFloat] = {}


class Metrics(_Model):
    """Window and bands for the figures of merit (docs/metrics.md)."""

    window_start_s: _Time = 40.0
    window_end_s: _Duration | None = None  # None: to the end
    settling_band_m: _Length = 0.5
    steady_window_s: _Duration = 5.0


class Divergence(_Model):
    """What counts as a lost run; any of these stops it."""

    max_error_m: Annotated[float, Number, Field(gt=0, le=1e6, allow_inf_nan=False)] = 1000.0
    min_alt_agl_m: Annotated[float, Number, Field(ge=0, le=10000, allow_inf_nan=False)] = 5.0
    stall_airspeed_mps: _Speed = 7.0
    stall_time_s: _Duration = 2.0


class Bound(_Model):
    min: FiniteFloat | None = None
    max: FiniteFloat | None = None


class Origin(_Model):
    lat_deg: Annotated[float, Number, Field(ge=-89, le=89)] = 52.0
    lon_deg: Annotated[float, Number, Field(ge=-180, le=180)] = 21.0


class Scenario(OmitAtDefault, _Model):
    name: PathName = "scenario"  # runs/<name>: one file name (harness/core/paths.py)
    description: str = ""
    aircraft: str = "zagi"
    duration_s: _Duration = 100.0  # at most an hour unless allow_long_run (harness/config/checks.py)
    sim_rate_hz: Annotated[float, Number, Field(ge=1, le=1000, allow_inf_nan=False)] = 120.0
    controller_rate_hz: Annotated[float, Number, Field(ge=1, le=1000, allow_inf_nan=False)] = 40.0
    seed: Annotated[int, Number, Field(ge=0, le=SEED_MAX)] = 0
    origin: Origin = Origin()
    leader: Leader = Leader()
    uav: Uav = Uav()
    controller: Annotated[SerializeAsAny[ControllerConfig], BeforeValidator(parse_controller)] = AapfPidConfig()
    # the plant (harness/backends/registry.py): jsbsim (the aircraft's 6-DoF model) or point_mass
    backend: Annotated[SerializeAsAny[BackendConfig], BeforeValidator(parse_backend)] = JSBSimConfig()
    limits: Limits = Limits()
    autopilot: Autopilot = Autopilot()
    gusts: Annotated[tuple[Gust, ...], Field(max_length=1000)] = ()
    # further wind models (harness/wind/: steady, step, shear, one_minus_cosine, ...), blowing
    # with the gusts; left out of the canonical form (and the hash) while empty
    wind: Annotated[tuple[Annotated[SerializeAsAny[WindConfig], BeforeValidator(parse_wind)], ...],
                    Field(max_length=100)] = ()
    turbulence: Turbulence = Turbulence()
    metrics: Metrics = Metrics()
    divergence: Divergence = Divergence()
    expect: dict[str, Bound] = {}
    # formation flight (harness/config/formation.py): empty, the single-UAV run of Figure 5
    followers: Annotated[tuple[Follower, ...], Field(max_length=32)] = ()
    formation: Formation = Formation()
    # Bounds for another aircraft flying the same scenario (--set aircraft=NAME): replace
    # ``expect`` when the scenario's aircraft is listed. The paper's gains give different, but
    # each measured, errors on each airframe (docs/reproduction/aircraft.md).
    expect_for: dict[str, dict[str, Bound]] = {}
    # what the UAV knows of its own position and velocity (harness/config/navigation.py): exact by default
    navigation: Navigation = Navigation()
    # An explicit override of the one-hour cap on duration_s (harness/config/checks.py). It
    # does not change the flight, so the canonical form (and the hash) leaves it out when off.
    allow_long_run: bool = False
    # Speeds outside the flown aircraft's envelope (its declaration's envelope:): refused
    # (check), or flown at its speeds (adapt) by the rule of harness/config/speeds.py. Left out
    # of the canonical form (and the hash) while it is check, as the scenarios before it.
    speeds: Literal["check", "adapt"] = "check"

    omit_at_default: ClassVar[tuple[str, ...]] = ("allow_long_run", "speeds", "wind")

    @model_validator(mode="after")
    def _consistent(self) -> Scenario:
        ratio = self.sim_rate_hz / self.controller_rate_hz
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise _FieldError(
                "controller_rate_hz",
                self.controller_rate_hz,
                f"must divide sim_rate_hz ({self.sim_rate_hz:g})",
            )
        if self.duration_s * self.controller_rate_hz < 2:
            raise _FieldError("duration_s", self.duration_s, "too short for one controller update")
        lim = self.limits
        if not lim.airspeed_min_mps <= self.uav.airspeed_mps <= lim.airspeed_max_mps:
            raise _FieldError(
                "uav.airspeed_mps", self.uav.airspeed_mps,
                f"outside the airspeed range {lim.airspeed_min_mps:g}-{lim.airspeed_max_mps:g} m/s",
            )
        for i, gust in enumerate(self.gusts):
            for t_name in ("start_s", "reverse_s"):
                t = getattr(gust, t_name)
                if t is not None and t >= self.duration_s:
                    raise _FieldError(f"gusts.{i}.{t_name}", t, f"beyond duration_s ({self.duration_s:g})")
        for i, w in enumerate(self.wind):
            late = [t for t in w.event_times_s() if t >= self.duration_s]
            if late:
                raise _FieldError(f"wind.{i}", late[0], f"changes the wind beyond duration_s ({self.duration_s:g})")
        checks.check_duration(self)
        checks.check_window(self)
        checks.check_expect(self)
        flyable.check_gusts_flyable(self)
        flyable.check_wind_flyable(self)
        checks.check_tuning(self)
        checks.check_followers(self)
        self.backend.check_scenario(self)
        speeds.check_speeds(self)
        for i, f in enumerate(self.followers):
            if not lim.airspeed_min_mps <= f.start.airspeed_mps <= lim.airspeed_max_mps:
                raise _FieldError(f"followers.{i}.start.airspeed_mps", f.start.airspeed_mps,
                                  f"outside the airspeed range {lim.airspeed_min_mps:g}-{lim.airspeed_max_mps:g} m/s")
        if self.leader.type == "aircraft" and not self.followers:
            raise _FieldError("leader.type", self.leader.type, "a leader aircraft needs followers")
        n_events = len(self.gust_event_times_s())
        known = summary_keys(n_events, plugins=False)
        if any(k not in known for keys in (self.expect, *self.expect_for.values()) for k in keys):
            known = summary_keys(n_events)  # the plug-in metrics are discovered only when a key needs them
        for key in self.expect:
            if key not in known:
                raise _FieldError(f"expect.{key}", key, "not a summary figure (see docs/metrics.md)")
        for name, bounds in self.expect_for.items():
            for key in bounds:
                if key not in known:
                    raise _FieldError(f"expect_for.{name}.{key}", key, "not a summary figure (see docs/metrics.md)")
        return self

    @property
    def expectations(self) -> dict[str, Bound]:
        """The ``expect`` bounds that apply to this scenario's aircraft."""
        return self.expect_for.get(self.aircraft, self.expect)

    # -- derived ----------------------------------------------------------------------
    @property
    def steps_per_update(self) -> int:
        return int(round(self.sim_rate_hz / self.controller_rate_hz))

    @property
    def n_updates(self) -> int:
        return int(math.floor(self.duration_s * self.controller_rate_hz + 1e-9)) + 1

    def canonical_dict(self) -> dict[str, Any]:
        # navigation at its default (exact) is not written: the scenarios of before keep their dump and hash
        return self.model_dump(mode="json", exclude={"navigation"} if self.navigation == Navigation() else None)

    def hash(self) -> str:
        """sha256 of the canonical JSON of the validated scenario (defaults filled in)."""
        text = json.dumps(self.canonical_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()

    def gust_event_times_s(self) -> list[float]:
        """Times at which the wind starts to change: gust starts and reversals, and the events
        of the ``wind`` models, sorted."""
        times = set()
        for g in self.gusts:
            times.add(g.start_s)
            if g.reverse_s is not None:
                times.add(g.reverse_s)
        for w in self.wind:
            times.update(w.event_times_s())
        return sorted(times)
