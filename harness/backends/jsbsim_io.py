"""The JSBSim adapter's per-step reads and writes (a part of :mod:`harness.backends.jsbsim`).

:class:`NodeIO` binds the property nodes the loop reads and writes every update once per
model load, and holds the backend's hot paths over them: the setpoints, the gust, the steps
and the state read as plain tuples in SI units. It never imports :mod:`jsbsim` itself: it
works on the nodes and the ``FGFDMExec`` that :class:`harness.backends.jsbsim.JSBSimBackend`
hands it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from harness.backends import properties as jp
from harness.backends.base import AircraftState
from harness.core.aircraft import AircraftSpec

_DEG_PER_RAD = 180.0 / math.pi
_NAN = math.nan


class NodeIO:
    """The cached nodes and the per-step methods of the JSBSim backend (a mixin: the backend
    sets ``_fdm``, ``_t0_s``, ``_lat0_deg``, ``_lon0_deg``, ``_m_per_deg_lat`` and
    ``_m_per_deg_lon``)."""

    _fdm: Any
    _t0_s: float
    _lat0_deg: float
    _lon0_deg: float
    _m_per_deg_lat: float
    _m_per_deg_lon: float
    spec: AircraftSpec

    def _bind_nodes(self, node: Callable[[jp.Prop], Any]) -> None:
        """Cache the nodes of the setpoints, the gust and the state read (``node(prop)``: the
        loaded model's node, or ValueError naming the property)."""

        # written every outer-loop tick
        self._n_heading_sp = node(jp.AP_HEADING_SETPOINT)
        self._n_pitch_sp = node(jp.AP_PITCH_SETPOINT)
        self._n_airspeed_sp = node(jp.AP_AIRSPEED_SETPOINT)
        self._n_gust = (node(jp.GUST_NORTH), node(jp.GUST_EAST), node(jp.GUST_DOWN))
        # read by state()
        self._n_time = node(jp.SIM_TIME)
        self._n_lat = node(jp.LAT_GEOD)
        self._n_lon = node(jp.LON)
        self._n_alt = node(jp.ALT_SL)
        self._n_agl = node(jp.ALT_AGL)
        self._n_vn = node(jp.V_NORTH)
        self._n_ve = node(jp.V_EAST)
        self._n_vd = node(jp.V_DOWN)
        self._n_vt = node(jp.VT)
        self._n_vg = node(jp.VG)
        self._n_phi = node(jp.PHI)
        self._n_theta = node(jp.THETA)
        self._n_psi = node(jp.PSI)
        self._n_alpha = node(jp.ALPHA)
        self._n_beta = node(jp.BETA)
        self._n_p = node(jp.P)
        self._n_q = node(jp.Q)
        self._n_r = node(jp.R)
        self._n_throttle = node(jp.THROTTLE_POS)

    def _bind_surfaces(self, node: Callable[[jp.Prop], Any]) -> None:
        """Cache the control surfaces' and the wind's nodes and build the state reads' getters."""
        surfaces = self.spec.surfaces
        self._n_aileron = node(jp.Prop(surfaces.aileron_pos, "rad"))
        self._n_elevator = node(jp.Prop(surfaces.elevator_pos, "rad"))
        self._n_rudder = node(jp.Prop(surfaces.rudder_pos, "rad")) if surfaces.rudder_pos else None
        self._n_wind = (node(jp.TOTAL_WIND_NORTH), node(jp.TOTAL_WIND_EAST), node(jp.TOTAL_WIND_DOWN))
        # bound getters in the order state() unpacks them (positional AircraftState fields)
        self._state_getters = tuple(
            n.get_double_value
            for n in (
                self._n_time, self._n_lat, self._n_lon, self._n_alt, self._n_agl,
                self._n_vn, self._n_ve, self._n_vd, self._n_vt, self._n_vg,
                self._n_phi, self._n_theta, self._n_psi, self._n_alpha, self._n_beta,
                self._n_p, self._n_q, self._n_r,
                self._n_throttle, self._n_aileron, self._n_elevator, *self._n_wind,
            )
        )
        self._rudder_get = self._n_rudder.get_double_value if self._n_rudder is not None else None
        self._loop_getters = (*self._state_getters[1:15], *self._state_getters[18:21],
                              self._rudder_get or (lambda: 0.0), *self._state_getters[21:])  # 0 without a rudder

    def set_setpoints(self, *, heading_rad: float, pitch_rad: float, airspeed_mps: float) -> None:
        """Command the autopilot channels (heading any value: wrap handled inside)."""
        self._n_heading_sp.set_double_value(heading_rad * _DEG_PER_RAD)
        self._n_pitch_sp.set_double_value(pitch_rad * _DEG_PER_RAD)
        self._n_airspeed_sp.set_double_value(airspeed_mps)

    def set_gust_ned_mps(self, north_mps: float, east_mps: float, down_mps: float) -> None:
        """Set the user gust (added to steady wind and turbulence), air-mass velocity NED."""
        n, e, d = self._n_gust
        n.set_double_value(north_mps * jp.FT_PER_M)
        e.set_double_value(east_mps * jp.FT_PER_M)
        d.set_double_value(down_mps * jp.FT_PER_M)

    def step(self) -> None:
        """Advance the model by ``dt_s``."""
        self._fdm.run()

    def step_many(self, n: int) -> None:
        """Advance the model by ``n * dt_s``."""
        run = self._fdm.run
        for _ in range(int(n)):
            run()

    def fly(self, heading_rad: float, pitch_rad: float, airspeed_mps: float, n: int) -> None:
        """:meth:`set_setpoints`, then ``n`` steps (the loop's call while the gust holds)."""
        self._n_heading_sp.set_double_value(heading_rad * _DEG_PER_RAD)
        self._n_pitch_sp.set_double_value(pitch_rad * _DEG_PER_RAD)
        self._n_airspeed_sp.set_double_value(airspeed_mps)
        run = self._fdm.run
        for _ in range(n):
            run()

    def state(self) -> AircraftState:
        """The current state in SI units, positions in the local north/east frame."""
        return AircraftState(*self.state_values())

    def state_values(self) -> tuple[float, ...]:
        """:meth:`state` as a plain tuple in :class:`AircraftState` field order (the hot loop's read).

        The 24 getters are called one by one in one tuple expression: the binding has no batch
        read, and a list comprehension over them cost a tenth more (docs/performance.md)."""
        (g_t, g_lat, g_lon, g_alt, g_agl, g_vn, g_ve, g_vd, g_vt, g_vg, g_phi, g_theta, g_psi, g_alpha, g_beta,
         g_p, g_q, g_r, g_thr, g_ail, g_elev, g_wn, g_we, g_wd) = self._state_getters
        ft = jp.M_PER_FT  # bound locally: read 9 times a sample
        rudder = self._rudder_get
        return (
            g_t() - self._t0_s,
            (g_lat() - self._lat0_deg) * self._m_per_deg_lat,
            (g_lon() - self._lon0_deg) * self._m_per_deg_lon,
            g_alt() * ft, g_agl() * ft, g_vn() * ft, g_ve() * ft, g_vd() * ft, g_vt() * ft, g_vg() * ft,
            g_phi(), g_theta(), g_psi(), g_alpha(), g_beta(), g_p(), g_q(), g_r(),
            g_thr(), g_ail(), g_elev(),
            rudder() if rudder is not None else 0.0,  # 0 without a rudder
            g_wn() * ft, g_we() * ft, g_wd() * ft,
        )

    def loop_values(self) -> tuple[float, ...]:
        """:meth:`state_values` without the four values the loop's fused update neither uses nor
        logs to a file (``time_s`` and the body rates ``p, q, r``: NaN here), four reads fewer."""
        (g_lat, g_lon, g_alt, g_agl, g_vn, g_ve, g_vd, g_vt, g_vg, g_phi, g_theta, g_psi, g_alpha, g_beta,
         g_thr, g_ail, g_elev, g_rud, g_wn, g_we, g_wd) = self._loop_getters
        ft = jp.M_PER_FT
        return (
            _NAN,
            (g_lat() - self._lat0_deg) * self._m_per_deg_lat,
            (g_lon() - self._lon0_deg) * self._m_per_deg_lon,
            g_alt() * ft, g_agl() * ft, g_vn() * ft, g_ve() * ft, g_vd() * ft, g_vt() * ft, g_vg() * ft,
            g_phi(), g_theta(), g_psi(), g_alpha(), g_beta(), _NAN, _NAN, _NAN,
            g_thr(), g_ail(), g_elev(), g_rud(),
            g_wn() * ft, g_we() * ft, g_wd() * ft,
        )

    def kernel_parts(self) -> tuple[tuple[Any, ...], tuple[Any, ...], tuple[float, ...]]:
        """What the loop's compiled update (harness.sim.loop_kernel) calls and converts with, for
        the model loaded now: :meth:`loop_values`'s getters; the setpoints' node setters and the
        step, as :meth:`fly` calls them; and the frame and units (``lat0_deg, m_per_deg_lat,
        lon0_deg, m_per_deg_lon``, metres per foot, degrees per radian)."""
        setters = (self._n_heading_sp.set_double_value, self._n_pitch_sp.set_double_value,
                   self._n_airspeed_sp.set_double_value, self._fdm.run)
        frame = (self._lat0_deg, self._m_per_deg_lat, self._lon0_deg, self._m_per_deg_lon, jp.M_PER_FT, _DEG_PER_RAD)
        return self._loop_getters, setters, frame
