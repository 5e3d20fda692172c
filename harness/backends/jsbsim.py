"""JSBSim implementation of :class:`harness.backends.base.Backend`.

This is the only module in the project that imports :mod:`jsbsim`. Everything it
hands out is plain SI data (:mod:`harness.backends.base`); property names come from the
catalog :mod:`harness.backends.properties`. Values written or read every step go through
property nodes cached once per model load (``get_node`` then
``set_double_value``/``get_double_value``), and SI <-> JSBSim units are converted
here and in :mod:`harness.backends.jsbsim_io` only. The per-step reads and writes on those
nodes (the setpoints, the gust, the steps, the state read) are
:class:`harness.backends.jsbsim_io.NodeIO`'s, which this class inherits.

Initialisation sequence (:meth:`JSBSimBackend.initialize`): load a fresh model (3 ms;
so no filter, actuator or integrator state survives from a previous run), start the engines
with the airframe frozen as the declaration's ``propulsion.start`` says (JSBSim's propeller
cannot start from 0 RPM under power without a one-step torque spike, its trim marches the RPM
with a 0.5 s step, and a piston or turbine engine must first be set running),
run the initial conditions, trim (the mode the aircraft's declaration names: longitudinal
for the rudderless Zagi, whose yaw axis JSBSim's full trim cannot zero), cancel the
propeller torque with the aileron trim where the declaration asks for it, then set the
autopilot setpoints to the trimmed state and engage it. The declaration's
``autopilot.settings`` (the generic autopilot's gains) are written right after each load.
Everything aircraft-specific comes from ``aircraft/<name>/aircraft.yaml``
(:class:`harness.core.aircraft.AircraftSpec`).
"""

from __future__ import annotations

import functools
import gc
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import jsbsim

from harness.backends import engines as engine_start, flown_trim, properties as jp
from harness.backends.base import BackendBase, InitialConditions, Limits, TrimReport
from harness.backends.capture import _captured_stdout  # noqa: F401
from harness.backends.jsbsim_io import NodeIO
from harness.backends.seeds import jsbsim_seed
from harness.backends.trim_axes import axis_with_control, failed_axis, failure_message
from harness.core.aircraft import AircraftSpec, aircraft_file, load_aircraft, project_root
from harness.core.geodesy import metres_per_degree

# Trim residual tolerances (JSBSim's own: 1e-3 ft/s^2 translational, 1e-4 rad/s^2 rotational,
# relaxed tenfold because we re-read them after the trim has restored the state).
_TRIM_TOL_TRANS_FPS2 = 1e-2
_TRIM_TOL_ROT_RADPS2 = 1e-3

_TRIM_MODES = {"longitudinal": 0, "full": 1}  # JSBSim do_trim modes


@functools.cache  # once per process
def _freeze_what_came_before() -> None:
    """Once per process, before its first backend exists: collect, then move everything alive
    (the imports, mostly) out of the cyclic collector's sight (``gc.freeze``). Every model and
    every object that can hold one comes after, so the full collection at each build
    (:meth:`JSBSimBackend._load`) still finds every dropped one, but no longer walks the
    modules: 0.2-0.3 s a build where Optuna, SQLAlchemy or a Dask worker is loaded, more than
    a short flight, to under a millisecond (docs/performance.md, the race)."""
    gc.collect()
    gc.freeze()


def absent_properties(root_dir: Path, aircraft: str, names: Iterable[str]) -> list[str]:
    """Those of ``names`` that the model ``aircraft`` of JSBSim root ``root_dir`` does not define
    once loaded (no node in its property tree): properties it reads that only FlightGear sets,
    whose first read stops JSBSim ("FGPropertyValue::GetValue() The property ... does not exist")."""
    os.environ.setdefault("JSBSIM_DEBUG", "0")
    fdm = jsbsim.FGFDMExec(str(root_dir), None)
    fdm.set_debug_level(0)
    with _captured_stdout():
        if not fdm.load_model(aircraft):
            raise ValueError(f"JSBSim failed to load aircraft {aircraft!r} from {root_dir}")
    pm = fdm.get_property_manager()
    return sorted({n for n in names if pm.get_node(n, False) is None})


class JSBSimBackend(NodeIO, BackendBase):
    """A JSBSim aircraft flown through its own FCS autopilot channels.

    ``aircraft`` names a folder ``<root_dir>/aircraft/<aircraft>/`` holding
    ``<aircraft>.xml``; ``root_dir`` defaults to the project root
    (:func:`harness.core.aircraft.project_root`: ``$AAPF_ROOT`` or the parent of ``harness``), the
    same folder the scenario validator looks in.
    """

    jsbsim_version: str = str(jsbsim.__version__)

    def __new__(cls, *args: Any, **kwargs: Any) -> JSBSimBackend:
        _freeze_what_came_before()  # before this backend exists: it is collected like every other
        return super().__new__(cls)

    def __init__(self, *, aircraft: str = "zagi", sim_rate_hz: float = 120.0, root_dir: Path | None = None) -> None:
        if not (isinstance(sim_rate_hz, (int, float)) and math.isfinite(sim_rate_hz) and sim_rate_hz > 0):
            raise ValueError(f"sim_rate_hz must be a positive finite number, got {sim_rate_hz!r}")
        root = Path(root_dir) if root_dir is not None else project_root()
        xml = aircraft_file(aircraft, root)
        if not xml.is_file():
            raise FileNotFoundError(f"aircraft {aircraft!r} not found: no file {xml}")
        self.aircraft = aircraft
        self.spec: AircraftSpec = load_aircraft(aircraft, root)
        # "jsbsim": JSBSim's trim; "flown": flown until settled (the envelope search may switch it)
        self.trim_method: str = self.spec.trim.method
        self.root_dir = root
        self.sim_rate_hz = float(sim_rate_hz)
        self.dt_s = 1.0 / self.sim_rate_hz
        self._turbulence: tuple[str, float, int, int] = ("none", 0.0, 0, 0)
        self._fg_directive: str | None = None  # stream_flightgear's output element (XML text)
        self._lat0_deg = 0.0
        self._lon0_deg = 0.0
        self._m_per_deg_lat = 1.0
        self._m_per_deg_lon = 1.0
        self._load()

    # ------------------------------------------------------------------ loading
    def _load(self) -> None:
        # JSBSim prints a banner to stdout from its constructor unless JSBSIM_DEBUG is 0.
        os.environ.setdefault("JSBSIM_DEBUG", "0")
        # the previous model goes first, and any dropped backend's (a backend is a reference cycle,
        # freed only by the cyclic collector): a model destroyed while another is being built or
        # trimmed corrupts it (the fokker50's engines started to NaN accelerations, trims that do
        # not converge at scattered speeds), so the dead ones go here, before anything runs
        for held in ("_fdm", "_model"):
            self.__dict__.pop(held, None)
        gc.collect()
        fdm = jsbsim.FGFDMExec(str(self.root_dir), None)
        fdm.set_debug_level(0)
        with _captured_stdout():  # a broken XML is reported by the exception, not printed
            loaded = fdm.load_model(self.aircraft)
        if not loaded:
            raise ValueError(f"JSBSim failed to load aircraft {self.aircraft!r} from {self.root_dir}")
        fdm.set_dt(self.dt_s)
        self._fdm = fdm
        pm = fdm.get_property_manager()

        def node(prop: jp.Prop) -> Any:
            n = pm.get_node(prop.name, False)
            if n is None:
                raise ValueError(f"aircraft {self.aircraft!r} has no property {prop.name!r}")
            return n

        self._node = node
        self._bind_nodes(node)
        engines = self.spec.propulsion.engines
        in_model = fdm.get_propulsion().get_num_engines()
        if in_model != len(engines):
            raise ValueError(f"aircraft {self.aircraft!r}: its aircraft.yaml declares {len(engines)} engine(s) "
                             f"(propulsion.engines), its model has {in_model}")
        for i in range(len(engines)):
            node(jp.throttle_cmd(i))  # each engine's throttle, written by the start and the trim
        self._model = engine_start.Model(self._get, self._set, lambda p: pm.get_node(p.name, False) is not None,
                                         fdm.run, fdm.run_ic)
        self._bind_surfaces(node)
        self._fresh = True
        if self._fg_directive is not None:  # attached before run_ic opens its socket; silent until trimmed
            self._attach_output(self._fg_directive)
            fdm.disable_output()
        self._t0_s = 0.0
        # the autopilot file's own values of what the declaration sets: the flown trim flies with them
        nodes = {name: pm.get_node(name, False) for name in self.spec.autopilot.settings}
        self._file_settings = {name: n.get_double_value() for name, n in nodes.items() if n is not None}
        for name, value in self.spec.autopilot.settings.items():  # the declaration's gains, before any run
            self._set(jp.Prop(name, ""), value)
        engine_start.start_engines(self._model, self.spec, self.dt_s)
        self._started_rpm = engine_start.propeller_rpms(self._model, self.spec)  # the stopped-engine rule's

    def _set(self, prop: jp.Prop, value: float) -> None:
        self._node(prop).set_double_value(float(value))

    def _get(self, prop: jp.Prop) -> float:
        return self._node(prop).get_double_value()

    # ------------------------------------------------------------------ Backend API
    def initialize(self, ic: InitialConditions, limits: Limits) -> TrimReport:
        """Reset to ``ic``, apply ``limits``, trim; setpoints start at the trimmed state."""
        _validate_limits(limits)
        if not self._fresh:  # a model that has been initialised before: start from a clean one
            self._load()
        self._fresh = False
        fdm = self._fdm
        self._set(jp.AP_ENGAGE, 0.0)
        self.set_limits(limits)
        self.set_gust_ned_mps(0.0, 0.0, 0.0)
        self._set(jp.TURB_TYPE, 0)  # calm air for the trim; the configured turbulence after it

        self._lat0_deg = float(ic.lat_deg)
        self._lon0_deg = float(ic.lon_deg)
        self._m_per_deg_lat, self._m_per_deg_lon = metres_per_degree(self._lat0_deg)  # WGS84, as JSBSim's earth
        lat = self._lat0_deg + ic.north_m / self._m_per_deg_lat
        lon = self._lon0_deg + ic.east_m / self._m_per_deg_lon

        self._set(jp.IC_TERRAIN_ELEVATION, 0.0)
        self._set(jp.IC_LAT_GEOD, lat)
        self._set(jp.IC_LON, lon)
        self._set(jp.IC_ALT_SL, ic.alt_m * jp.FT_PER_M)
        self._set(jp.IC_PSI_TRUE, math.degrees(ic.heading_rad))
        for p in (jp.IC_GAMMA, jp.IC_PHI, jp.IC_BETA, jp.IC_P, jp.IC_Q, jp.IC_R):
            self._set(p, 0.0)
        self._set(jp.IC_VT, ic.airspeed_mps * jp.FT_PER_M)
        for p in (jp.AILERON_CMD, jp.ELEVATOR_CMD, jp.RUDDER_CMD, jp.PITCH_TRIM_CMD):
            self._set(p, 0.0)
        engine_start.set_throttles(self._model, self.spec, self.spec.propulsion.start.throttle)  # the trim's guess
        fdm.run_ic()

        if self.trim_method == "flown":  # the model flown until settled (harness/backends/flown_trim.py)
            flown = flown_trim.fly_level(self._model, self.spec, airspeed_mps=ic.airspeed_mps, alt_m=ic.alt_m,
                                         heading_rad=ic.heading_rad, dt_s=self.dt_s, started_rpm=self._started_rpm,
                                         file_settings=self._file_settings)
            ok, message, axis, stopped, diverged = flown.ok, flown.message, flown.axis, flown.stopped, flown.diverged
            # it flew on while settling: the local frame's origin moves with it, so it starts where ic puts it
            self._lat0_deg = self._get(jp.LAT_GEOD) - ic.north_m / self._m_per_deg_lat
            self._lon0_deg = self._get(jp.LON) - ic.east_m / self._m_per_deg_lon
        else:
            ok, message, axis, stopped, diverged = self._jsbsim_trim(ic)
            engine_start.hold_trimmed_n1(self._model, self.spec)  # FGTurboProp idles N1 after a trim

        self._apply_turbulence()
        theta = self._get(jp.THETA)
        vt_mps = self._get(jp.VT) * jp.M_PER_FT
        self._n_heading_sp.set_double_value(math.degrees(self._get(jp.PSI)))
        self._n_pitch_sp.set_double_value(math.degrees(theta))
        self._n_airspeed_sp.set_double_value(vt_mps)
        self._set(jp.AP_ENGAGE, 1.0)
        self._t0_s = self._n_time.get_double_value()  # run_ic does not reset sim time
        if self._fg_directive is not None:
            fdm.enable_output()  # the flight from its trimmed start, not the spin-up at 0 N 0 E
        return TrimReport(
            ok=ok,
            airspeed_mps=vt_mps,
            alpha_rad=self._get(jp.ALPHA),
            pitch_rad=theta,
            throttle=self._get(jp.THROTTLE_CMD),
            elevator_norm=self._get(jp.PITCH_TRIM_CMD) + self._get(jp.ELEVATOR_CMD),  # the flown trim's in the latter
            message=message,
            axis=axis,
            engines_stopped=stopped,
            diverged=diverged,
        )

    def _jsbsim_trim(self, ic: InitialConditions) -> tuple[bool, str, str, tuple[int, ...], bool]:
        """JSBSim's own trim from the initial conditions run: (ok, message, axis, engines stopped, diverged)."""
        fdm = self._fdm
        ok, message, axis = True, "", ""
        with _captured_stdout() as captured:
            try:
                fdm.do_trim(_TRIM_MODES[self.spec.trim.mode])
            except jsbsim.TrimFailureError as exc:
                ok, message = False, str(exc).strip()
            except RuntimeError as exc:  # older bindings raise a plain RuntimeError
                ok, message = False, str(exc).strip()
        said = " ".join(line.strip() for line in captured.text.splitlines() if line.strip())
        stopped: tuple[int, ...] = ()
        if not ok:
            axis = failed_axis(said)
            stopped = engine_start.stopped_engines(self._model, self.spec, self._started_rpm)
            if stopped:
                how = engine_start.stopped_how(self._model, stopped[0])
                said = (f"engine {', '.join(map(str, stopped))} stopped in the trim ({how}); "
                        + said)
            message = failure_message(axis, airspeed_mps=ic.airspeed_mps, alt_m=ic.alt_m, mode=self.spec.trim.mode,
                                      said=" ".join(w for w in (message, said) if w), envelope=self._envelope_text(),
                                      side=self._side(ic.airspeed_mps))

        residuals = {
            "udot_fps2": self._get(jp.UDOT),
            "wdot_fps2": self._get(jp.WDOT),
            "qdot_radps2": self._get(jp.QDOT),
        }
        if ok:
            bad = [
                f"{k}={v:.3g}"
                for k, v in residuals.items()
                if not math.isfinite(v)
                or abs(v) > (_TRIM_TOL_ROT_RADPS2 if k.startswith("q") else _TRIM_TOL_TRANS_FPS2)
            ]
            if bad:
                ok, axis = False, axis_with_control(bad[0].split('_')[0])
                message = failure_message(axis, airspeed_mps=ic.airspeed_mps, alt_m=ic.alt_m, mode=self.spec.trim.mode,
                                          said="residuals out of tolerance: " + ", ".join(bad),
                                          envelope=self._envelope_text(), side=self._side(ic.airspeed_mps))
        if ok:
            message = (
                "{mode} trim ok (udot {udot_fps2:.1e} ft/s^2, wdot {wdot_fps2:.1e} ft/s^2, "
                "qdot {qdot_radps2:.1e} rad/s^2)"
            ).format(mode=self.spec.trim.mode, **residuals)
            if self.spec.trim.propeller_torque == "aileron":
                self._trim_aileron()
                ail_rad = self._get(jp.AILERON_CMD) * self.spec.trim.aileron_full_rad
                message += f"; aileron trim {ail_rad:.4f} rad cancels the propeller torque"
        return ok, message, axis, stopped, not ok and not all(math.isfinite(v) for v in residuals.values())

    def _envelope_text(self) -> str:
        env = self.spec.envelope
        return "" if env is None else env.describe(self.aircraft)

    def _side(self, airspeed_mps: float) -> str:
        env = self.spec.envelope
        return "" if env is None else ("high" if airspeed_mps > env.cruise_mps else "low")

    def _trim_aileron(self) -> None:
        """Aileron that cancels the propeller's roll moment: da = -L_prop / (Clda qbar S b)."""
        qsb = self._get(jp.QBAR) * self._get(jp.WING_AREA) * self._get(jp.WING_SPAN)
        if qsb <= 0.0:
            return
        trim = self.spec.trim
        assert trim.cl_da_per_rad is not None  # the declaration's validator requires it here
        da_rad = -self._get(jp.ROLL_MOMENT_PROP) / (trim.cl_da_per_rad * qsb)
        self._set(jp.AILERON_CMD, max(-1.0, min(1.0, da_rad / trim.aileron_full_rad)))

    def set_limits(self, limits: Limits) -> None:
        """Write the inner-loop saturations to the autopilot (may be called at any time)."""
        _validate_limits(limits)
        self._set(jp.AP_ROLL_LIMIT, math.degrees(limits.roll_limit_rad))
        self._set(jp.AP_PITCH_LIMIT, math.degrees(limits.pitch_limit_rad))
        self._set(jp.AP_AIRSPEED_MIN, limits.airspeed_min_mps)
        self._set(jp.AP_AIRSPEED_MAX, limits.airspeed_max_mps)

    def set_turbulence(self, *, kind: str, windspeed_20ft_mps: float, severity: int, seed: int) -> None:
        """Configure JSBSim turbulence: kind in {"none", "milspec", "tustin"}."""
        if kind not in jp.TURB_TYPE_CODES:
            raise ValueError(f"turbulence kind must be one of {sorted(jp.TURB_TYPE_CODES)}, got {kind!r}")
        if not (0 <= int(severity) <= 7):
            raise ValueError(f"turbulence severity must be in 0..7, got {severity!r}")
        if not (math.isfinite(windspeed_20ft_mps) and windspeed_20ft_mps >= 0):
            raise ValueError(f"windspeed_20ft_mps must be >= 0, got {windspeed_20ft_mps!r}")
        self._turbulence = (kind, float(windspeed_20ft_mps), int(severity), jsbsim_seed(int(seed)))
        self._apply_turbulence()

    def _apply_turbulence(self) -> None:
        kind, wind_mps, severity, seed = self._turbulence
        self._set(jp.SIM_RANDOM_SEED, seed)
        self._set(jp.ATMOSPHERE_RANDOM_SEED, seed)
        self._set(jp.TURB_TYPE, jp.TURB_TYPE_CODES[kind])
        self._set(jp.TURB_WINDSPEED_20FT, wind_mps * jp.FT_PER_M)
        self._set(jp.TURB_SEVERITY, severity)


    def versions(self) -> dict[str, str]:
        return {"jsbsim": self.jsbsim_version}

    def apply_tuning(self, values: Mapping[str, float]) -> None:
        """Write the scenario's ``autopilot.tuning`` (names and ranges validated against the
        aircraft's declaration) after the trim. :meth:`initialize` engages the autopilot
        without stepping the model, so values written here act from the first step on, as if
        written before engaging; the trim itself does not use the autopilot."""
        tunable = self.spec.autopilot.tunable
        for name, value in values.items():
            if name not in tunable:
                raise ValueError(f"aircraft {self.aircraft!r} declares no tunable property {name!r}")
            self._set(jp.Prop(name, tunable[name].unit), value)

    # ------------------------------------------------------------------ extras
    def stream_flightgear(self, directive_xml: str) -> None:
        """Send FlightGear's FDM packets from the next :meth:`initialize` on, through the output
        element ``directive_xml`` (harness.backends.flightgear.output_directive)."""
        self._fg_directive = directive_xml
        self._fresh = False  # initialize loads a model that carries the output

    def _attach_output(self, xml: str) -> None:
        import tempfile

        with tempfile.TemporaryDirectory() as tmp:  # JSBSim parses the file at once
            path = Path(tmp) / "flightgear.xml"
            path.write_text(xml, encoding="utf-8")
            if not self._fdm.set_output_directive(str(path)):
                raise ValueError(f"JSBSim refused the output directive {xml.strip()!r}")

    def governed_blade_deg(self, airspeed_mps: float, duration_s: float = 5.0) -> tuple[float, ...]:
        """Each propeller's blade angle under its own governor after ``duration_s`` at full power and
        ``airspeed_mps`` (:func:`harness.backends.engines.governed_blade_deg`), on a fresh model."""
        self._load()
        self._fresh = False  # the next initialize starts from a clean model
        return engine_start.governed_blade_deg(self._model, self.spec, airspeed_mps, self.dt_s, duration_s)

    def full_power_hp(self, airspeed_mps: float, duration_s: float) -> tuple[float, ...]:
        """Each engine's shaft power [hp] at full throttle (:func:`harness.backends.engines.full_power_hp`)."""
        self._load()
        self._fresh = False
        return engine_start.full_power_hp(self._model, self.spec, airspeed_mps, self.dt_s, duration_s)

    def get_property(self, prop: jp.Prop) -> float:
        """Read any catalogued property (tests and diagnostics; not for the hot loop)."""
        return self._get(prop)

    def set_property(self, prop: jp.Prop, value: float) -> None:
        """Write any catalogued property, e.g. an autopilot gain (tests and tuning)."""
        self._set(prop, value)


def _validate_limits(limits: Limits) -> None:
    checks = (
        ("roll_limit_rad", limits.roll_limit_rad, 0.0 < limits.roll_limit_rad < math.pi / 2),
        ("pitch_limit_rad", limits.pitch_limit_rad, 0.0 < limits.pitch_limit_rad < math.pi / 2),
        ("airspeed_min_mps", limits.airspeed_min_mps, limits.airspeed_min_mps > 0.0),
        ("airspeed_max_mps", limits.airspeed_max_mps, limits.airspeed_max_mps >= limits.airspeed_min_mps),
    )
    for name, value, ok in checks:
        if not (math.isfinite(value) and ok):
            raise ValueError(f"Limits.{name} out of range: {value!r}")


def package_root() -> Path:
    """The JSBSim root folder shipped inside the jsbsim package (its ``aircraft/``, ``engine/``,
    ``systems/``): where ``aapf-aircraft new NAME --from jsbsim:MODEL`` finds MODEL."""
    return Path(jsbsim.get_default_root_dir())
