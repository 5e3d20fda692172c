"""What a failed JSBSim trim says: which axis would not trim, and what to try.

JSBSim's trim pairs each acceleration it zeroes with the control it moves (``FGTrim``): udot
with the throttle, wdot with the angle of attack, qdot with the pitch trim (elevator), and in
the full trim also vdot with the roll angle, pdot with the aileron, rdot with the rudder. When
a control reaches its range's end before its axis is zeroed it prints "Sorry, <axis> doesn't
appear to be trimmable"; otherwise it gives up after its iterations without naming one. The
adapter captures that text (harness/backends/jsbsim.py); these functions turn it into the one
line a user reads (pure: no JSBSim here).
"""

from __future__ import annotations

import re

# axis -> (the control JSBSim moves for it, what to try when it runs out)
AXES = {
    "udot": ("throttle", "the thrust cannot balance the drag at this speed: fly slower (within the "
             "aircraft's envelope), or check propulsion.engines and propulsion.start (are the engines running?)"),
    "wdot": ("alpha", "no angle of attack within the model's alpha limits gives the lift for level flight: "
             "fly faster (the wing stalls below its envelope) or lower"),
    "qdot": ("elevator", "the elevator's range cannot balance the pitching moment: fly within the aircraft's "
             "envelope, or check the model's centre of gravity and trim.elevator_full_rad"),
    "vdot": ("roll angle", "the side force does not balance: use trim.mode: longitudinal"),
    "pdot": ("aileron", "the roll moment does not balance (the propeller torque?): use trim.mode: longitudinal "
             "with trim.propeller_torque: aileron"),
    "rdot": ("rudder", "the yaw moment does not balance (no rudder?): use trim.mode: longitudinal"),
}
# Where the speed lies against the aircraft's envelope changes the advice of two axes: past the top,
# "fly faster" would lead away from level flight.
_BY_SIDE = {
    ("udot", "low"): "the thrust cannot balance the drag this slow (behind the power curve): fly faster, within "
                     "the aircraft's envelope, or check propulsion.engines and propulsion.start",
    ("wdot", "high"): "no angle of attack JSBSim's trim finds gives level flight this fast (the throttle and the "
                      "elevator are not the limit): fly slower, within the aircraft's envelope",
}
_NO_AXIS = ("JSBSim named no axis (its iterations did not converge): try an airspeed inside the aircraft's "
            "envelope, or trim.mode: longitudinal")
_SORRY = re.compile(r"Sorry,\s+(\w+)\s+doesn't appear to be trimmable")


def failed_axis(said: str) -> str:
    """``"udot/throttle"`` from JSBSim's captured words, or ``""`` when it named no axis."""
    m = _SORRY.search(said)
    return "" if m is None else axis_with_control(m.group(1))


def axis_with_control(axis: str) -> str:
    """``"udot"`` -> ``"udot/throttle"``: the axis and the control JSBSim's trim moves for it."""
    return f"{axis}/{AXES.get(axis, ('?', ''))[0]}"


def what_to_try(axis: str, side: str = "") -> str:
    """The advice for ``axis`` (as :func:`failed_axis` gives it; ``""``: none named) at a speed
    below (``side`` "low") or above ("high") the envelope's cruise, or where it is not known."""
    name = axis.split("/", 1)[0]
    entry = AXES.get(name)
    return _BY_SIDE.get((name, side)) or (entry[1] if entry else _NO_AXIS)


def failure_message(axis: str, *, airspeed_mps: float, alt_m: float, mode: str, said: str,
                    envelope: str = "", side: str = "") -> str:
    """One line: the axis, the speed and configuration, what to try (with the aircraft's declared
    ``envelope``, as text, where it has one), and JSBSim's own words."""
    where = f"at {airspeed_mps:.3g} m/s, {alt_m:.4g} m, {mode} trim"
    head = f"{axis} would not trim {where}" if axis else f"did not converge {where}"
    known = f"; its envelope: {envelope}" if envelope else ""
    words = f" (JSBSim: {said})" if said else ""
    return f"JSBSim trim failed: {head}; {what_to_try(axis, side)}{known}{words}"
