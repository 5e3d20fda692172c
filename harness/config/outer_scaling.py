"""The outer loop and the route scaled to the flown aircraft (docs/outer_loop_scaling.md).

Two rules, each applied to the scenario document once its overrides are in, each leaving what
was set explicitly (``--set``, a sweep's ``set`` or grid) as set, each noted on stderr:

1. **The outer loop in the time scale of the aircraft's heading hold** (:func:`scale_controller`).
   The controllers' gains were tuned on the Zagi, whose heading hold has the time constant
   :data:`REFERENCE_HEADING_TAU_S`. An aircraft whose heading hold is slower, ``tau_psi`` (its
   ``aapf/heading-tau-s``: the scenario's ``autopilot.tuning``, else its declaration's
   ``autopilot.settings``, else its autopilot file's default), flies the outer loop ``s = tau_psi /
   REFERENCE_HEADING_TAU_S`` times slower: every gain whose unit holds seconds to the power ``n``
   (the controller's :attr:`~harness.controllers.registry.ControllerSpec.time_powers`) is
   multiplied by ``s**n``. ``s`` is at least 1: a faster heading hold (the Ultra Stick's) keeps
   the gains, so the shipped aircraft fly exactly the gains they were tuned with. Where the
   declaration holds an ``outer_loop.time_scale`` measured on the model (``aapf-aircraft tune``,
   :mod:`harness.autopilot.outer_tune`) for the heading hold flown, that ``s`` is flown instead.
2. **The route's turns at the bank they were written for** (:func:`scale_route`), with ``speeds:
   adapt``'s factor ``k`` (harness/config/speeds.py): a turn's bank is ``atan(V omega / g) =
   atan(V^2 / (g R))``, so at ``k`` times the speed a turn's course rate is divided by ``k`` and
   a radius (a turn's, an orbit's) multiplied by ``k^2``. Durations, climbs and gusts are kept.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from typing import Any

from harness.backends.properties import GENERIC_AP
from harness.core.aircraft import AircraftError, aircraft_file, load_aircraft

REFERENCE_HEADING_TAU_S = 1.2
"""The Zagi autopilot's ``aapf/heading-tau-s``, the heading hold the controllers' gains were tuned on."""
HEADING_TAU = GENERIC_AP.HEADING_TAU.name


def time_scale(heading_tau_s: float) -> float:
    """The outer loop's time scale ``s`` for a heading hold of ``heading_tau_s`` (rule 1): at least 1."""
    return max(1.0, heading_tau_s / REFERENCE_HEADING_TAU_S)


def scaled_gain(value: float, power: int, s: float) -> float:
    """A gain whose unit holds seconds to the ``power``, at the time scale ``s``, to 6 significant digits."""
    return value if s == 1.0 or power == 0 else float(f"{value * s ** power:.6g}")


def heading_tau_s(aircraft: str, tuning: Mapping[str, Any]) -> float | None:
    """The flown ``aapf/heading-tau-s`` of ``aircraft`` (rule 1's order), or None where none is declared."""
    if isinstance(tuning.get(HEADING_TAU), (int, float)):
        return float(tuning[HEADING_TAU])
    try:
        spec = load_aircraft(aircraft)
    except AircraftError:
        return None  # a missing or bad aircraft is reported on its own
    if HEADING_TAU in spec.autopilot.settings:
        return float(spec.autopilot.settings[HEADING_TAU])
    try:
        root = ET.parse(aircraft_file(aircraft).parent / spec.autopilot.file).getroot()
    except (OSError, ET.ParseError):
        return None
    for prop in root.iter("property"):
        if (prop.text or "").strip() == HEADING_TAU and prop.get("value") is not None:
            try:
                return float(prop.get("value", ""))
            except ValueError:
                return None
    return None


def _measured(aircraft: str, heading_tau_s: float):
    """The declaration's ``outer_loop`` where it was measured with this heading hold (``heading_tau_s``
    [s], to 1e-6 of it), else None."""
    try:
        outer = load_aircraft(aircraft).outer_loop
    except AircraftError:
        return None
    if outer is not None and abs(outer.heading_tau_s - heading_tau_s) <= 1e-6 * heading_tau_s:
        return outer
    return None


def flown_time_scale(aircraft: str, heading_tau_s: float) -> tuple[float, bool]:
    """``(s, measured)``: the declaration's measured ``outer_loop.time_scale`` where it was measured
    with this heading hold (:func:`_measured`), else :func:`time_scale`."""
    outer = _measured(aircraft, heading_tau_s)
    return (outer.time_scale, True) if outer is not None else (time_scale(heading_tau_s), False)


def linear_pid_damping(aircraft: str, heading_tau_s: float) -> tuple[float, float] | None:
    """``(kd_y, s_y)``: the linear PID's lateral velocity gain and the lateral axis's time scale
    measured with it (``outer_loop.linear_pid`` of the declaration, for this heading hold), else None."""
    outer = _measured(aircraft, heading_tau_s)
    lp = outer.linear_pid if outer is not None else None
    return (lp.kd_y, lp.time_scale_y) if lp is not None else None


def linear_pid_speed_feedback(aircraft: str, heading_tau_s: float) -> float | None:
    """The linear PID's along-track speed feedback ``kd_x`` measured on the aircraft
    (``outer_loop.linear_pid.kd_x`` of the declaration, for this heading hold), else None."""
    outer = _measured(aircraft, heading_tau_s)
    lp = outer.linear_pid if outer is not None else None
    return lp.kd_x if lp is not None else None


def flies_the_model(backend: Any) -> bool:
    """Whether the document's backend flies the aircraft's JSBSim model (a bad one: validation says)."""
    from harness.backends.registry import DEFAULT_BACKEND, backend_spec, canonical_backend

    kind = backend.get("type") if isinstance(backend, Mapping) else backend
    name = canonical_backend(kind) if isinstance(kind, str) else (DEFAULT_BACKEND if kind is None else None)
    return name is not None and backend_spec(name).config.flies_aero_tables


def _explicit(path: tuple[str, ...], given: Sequence[tuple[str, ...]]) -> bool:
    return any(path[: len(g)] == g for g in given)


def scale_controller(data: dict, given: Sequence[tuple[str, ...]], notes: list[str] | None = None) -> None:
    """Rule 1 on the document ``data``, in place: the controller's gains at the flown aircraft's time
    scale. A backend that does not fly the aircraft's JSBSim model (the point mass, whose heading lag
    is its own), a formation (its followers fly aircraft of their own) and an unknown controller
    are left."""
    from harness.controllers.registry import DEFAULT_CONTROLLER, controller_spec

    aircraft = data.get("aircraft") or "zagi"
    controller = data.get("controller")
    if not flies_the_model(data.get("backend")) or data.get("followers") or not isinstance(aircraft, str):
        return
    if controller is not None and not isinstance(controller, dict):
        return  # validation reports it
    autopilot = data.get("autopilot")
    tuning = autopilot.get("tuning") if isinstance(autopilot, Mapping) else None
    tau = heading_tau_s(aircraft, tuning if isinstance(tuning, Mapping) else {})
    if tau is None:
        return
    s, measured = flown_time_scale(aircraft, tau)
    kind = (controller or {}).get("type") or DEFAULT_CONTROLLER
    damping = linear_pid_damping(aircraft, tau) if kind == "linear_pid" else None
    # the lateral axis at the time scale measured with its kd_y; the others at time_scale
    s_y = damping[1] if damping is not None and _damp_linear_pid(data, damping[0], given, aircraft, notes) else s
    if kind == "linear_pid" and (kd_x := linear_pid_speed_feedback(aircraft, tau)) is not None:
        _set_measured(data, "kd_x", kd_x, given, aircraft, notes)
    if s == 1.0 and s_y == 1.0:
        return
    try:
        spec = controller_spec(kind)
    except Exception:  # an unknown type: validation reports it
        return
    if not spec.time_powers:
        if notes is not None:
            notes.append(f"outer loop: {kind} declares no gain time units; flown as written on {aircraft} "
                         f"(heading hold {tau:g} s)")
        return
    node = data.setdefault("controller", {}) if controller is None else controller
    changed = []
    for name, power in spec.time_powers.items():
        if _explicit(("controller", name), given):
            continue
        old = node.get(name, spec.config.model_fields[name].default)
        if not isinstance(old, (int, float)) or isinstance(old, bool):
            continue  # validation reports it
        new = scaled_gain(float(old), power, s_y if name.endswith("_y") else s)
        if new != old:
            node[name] = new
            changed.append(f"{name} {old:g} -> {new:g}")
    if notes is not None and changed:
        why = (f"x {s:.4g}, measured on the model for its heading hold of {tau:g} s (outer_loop of its declaration; "
               f"tau / {REFERENCE_HEADING_TAU_S:g} s would be x {time_scale(tau):.4g})" if measured else
               f"{tau:g} s, x {s:.4g} the {REFERENCE_HEADING_TAU_S:g} s the gains were tuned on")
        lateral = f"; the lateral axis x {s_y:.4g}, measured with its kd_y" if s_y != s else ""
        notes.append(f"outer loop: at the time scale of {aircraft}'s heading hold ({why}{lateral}): "
                     + ", ".join(changed))


def _damp_linear_pid(data: dict, kd_y: float, given: Sequence[tuple[str, ...]], aircraft: str,
                     notes: list[str] | None) -> bool:
    """The linear PID's ``kd_y`` measured on the aircraft (no unit of time: rule 1 leaves it) where
    the document leaves it at its default; whether it did (else the time scale measured at the
    default does not apply either)."""
    from harness.controllers.registry import controller_spec

    node = data.setdefault("controller", {})
    default = controller_spec("linear_pid").config.model_fields["kd_y"].default
    if _explicit(("controller", "kd_y"), given) or node.get("kd_y", default) != default:
        return False
    node["kd_y"] = kd_y
    if notes is not None and kd_y != default:
        notes.append(f"outer loop: kd_y {default:g} -> {kd_y:g}, the lateral velocity gain measured on {aircraft} "
                     "(outer_loop.linear_pid of its declaration)")
    return True


def _set_measured(data: dict, key: str, value: float, given: Sequence[tuple[str, ...]], aircraft: str,
                  notes: list[str] | None) -> None:
    """The linear PID's gain ``key`` measured on the aircraft, where the document leaves it at its default."""
    from harness.controllers.registry import controller_spec

    node = data.setdefault("controller", {})
    default = controller_spec("linear_pid").config.model_fields[key].default
    if _explicit(("controller", key), given) or node.get(key, default) != default or value == default:
        return
    node[key] = value
    if notes is not None:
        notes.append(f"outer loop: {key} {default:g} -> {value:g}, measured on {aircraft} "
                     "(outer_loop.linear_pid of its declaration)")


def scale_route(data: dict, k: float, given: Sequence[tuple[str, ...]], notes: list[str] | None = None) -> None:
    """Rule 2 on the document ``data``, in place, at ``speeds: adapt``'s factor ``k``. An orbit whose
    centre is given is left (its centre follows from its radius)."""
    leader = data.get("leader")
    segments = leader.get("segments") if isinstance(leader, Mapping) else None
    if k == 1.0 or not isinstance(segments, list):
        return
    changed = []
    for i, seg in enumerate(segments):
        if not isinstance(seg, dict) or seg.get("type") not in ("turn", "orbit"):
            continue
        if seg.get("centre_north_m") is not None or seg.get("centre_east_m") is not None:
            continue
        for key, factor in (("course_rate_deg_s", 1.0 / k), ("radius_m", k * k)):
            value = seg.get(key)
            path = ("leader", "segments", str(i), key)
            if isinstance(value, (int, float)) and not isinstance(value, bool) and not _explicit(path, given):
                seg[key] = float(f"{value * factor:.6g}")
                changed.append(f"{'.'.join(path)} {value:g} -> {seg[key]:g}")
    if notes is not None and changed:
        notes.append(f"speeds: adapt: the route's turns at their written bank (course rate / {k:.4g}, radius x "
                     f"{k * k:.4g}): " + ", ".join(changed))
