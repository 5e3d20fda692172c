"""A run's or a formation's Tacview recording (:mod:`harness.outputs.acmi`), from its result or its files.

Objects (hex ids): a plain run's UAV ``101`` and the point it tracks ``201``; a formation's
leader ``100`` (the virtual point or the leader aircraft), its followers ``101``, ``102``, ...
with ``Group`` (the scenario's name) and ``Slot`` (0 the leader, i the i-th follower), and each
follower's slot point ``201``, ``202``, ... Bookmarks: each gust's start and reversal, a
divergence, and every loss of link messages (a burst as one bookmark).

The losses are read from the time series alone, so that ``aapf-export`` finds them in a
finished run's files: the follower's ``link_age_s`` (the age of the leader information it
used) drops when a message arrives, so ``time_s - link_age_s`` is the stamp of every message
received; a message the link sent (on the schedule of :class:`harness.sim.datalink.Link`) whose
stamp is never seen, though its latency had passed before the run ended, was lost. A loss of
the very first message cannot be seen (the follower holds the briefing of the same time).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from harness.outputs.acmi import Bookmark, Track, acmi_text

UAV_ID, POINT_ID, LEADER_ID = 0x101, 0x201, 0x100
AIRCRAFT, MARKER = "Air+FixedWing", "Navaid+Waypoint"


def data_source(versions: Mapping[str, Any]) -> str:
    """``aapf-pid-harness 0.1.0; JSBSim 1.3.3`` from a run's ``versions``."""
    names = {"aapf_pid_harness": "aapf-pid-harness", "jsbsim": "JSBSim"}
    return "; ".join(f"{names.get(k, k)} {v}" for k, v in versions.items())


def gust_bookmarks(scenario, t_end_s: float) -> list[Bookmark]:
    """Each gust's start and reversal flown before ``t_end_s``."""
    out = []
    for i, g in enumerate(scenario.gusts, start=1):
        where = g.direction if g.direction is not None else f"direction_ned {list(g.direction_ned)}"
        if g.start_s <= t_end_s + 1e-9:
            out.append(Bookmark(g.start_s, f"gust {i} begins: {where}, {g.amplitude_mps:g} m/s over {g.length_m:g} m"))
        if g.reverse_s is not None and g.reverse_s <= t_end_s + 1e-9:
            out.append(Bookmark(g.reverse_s, f"gust {i} reverses"))
    return out


def send_updates(n_updates: int, rate_hz: float | None, controller_rate_hz: float) -> list[int]:
    """The controller updates at which the link sends (the schedule of ``Link.estimate``)."""
    dt = 1.0 / controller_rate_hz
    period = math.inf if rate_hz is None else 1.0 / rate_hz
    out, next_s = [], 0.0
    for k in range(n_updates):
        t = k * dt
        if t + 1e-9 >= next_s:
            out.append(k)
            next_s = (math.floor((t + 1e-9) / period) + 1) * period if math.isfinite(period) else -math.inf
    return out


def lost_messages(time_s: np.ndarray, age_s: np.ndarray, rate_hz: float | None, latency_s: float,
                  controller_rate_hz: float) -> list[int]:
    """The updates whose message was lost (the module's docstring says how they are found)."""
    ok = np.isfinite(age_s)
    seen = set(np.rint((time_s[ok] - age_s[ok]) * controller_rate_hz).astype(np.int64).tolist())
    t_end = float(time_s[ok][-1]) if ok.any() else -math.inf
    dt = 1.0 / controller_rate_hz
    return [k for k in send_updates(len(time_s), rate_hz, controller_rate_hz)
            if k > 0 and k not in seen and k * dt + latency_s <= t_end + 1e-9]


def dropout_bookmarks(name: str, lost: Sequence[int], sends: Sequence[int],
                      controller_rate_hz: float) -> list[Bookmark]:
    """One bookmark per burst of consecutive lost messages."""
    index = {k: i for i, k in enumerate(sends)}
    out: list[Bookmark] = []
    run: list[int] = []
    for k in list(lost) + [None]:
        if k is not None and run and index[k] == index[run[-1]] + 1:
            run.append(k)
            continue
        if run:
            t0, t1 = run[0] / controller_rate_hz, run[-1] / controller_rate_hz
            what = f"message of {t0:.3f} s lost" if len(run) == 1 else f"{len(run)} messages lost ({t0:.3f}-{t1:.3f} s)"
            out.append(Bookmark(t0, f"link to {name}: {what}"))
        run = [k] if k is not None else []
    return out


def _cols(columns: Sequence[str], data: np.ndarray) -> dict[str, np.ndarray]:
    return {c: data[:, i] for i, c in enumerate(columns)}


def _end(time_s: np.ndarray, diverged: bool, rate_hz: float) -> float | None:
    return float(time_s[-1]) + 1.0 / rate_hz if diverged and len(time_s) else None


def uav_track(c: Mapping[str, np.ndarray], object_id: int, aircraft: str, callsign: str,
              props: tuple[tuple[str, str], ...] = (), removed_s: float | None = None) -> Track:
    return Track(object_id, aircraft, AIRCRAFT, "Blue", c["time_s"], c["uav_north_m"], c["uav_east_m"],
                 c["uav_alt_m"], c["heading_deg"], c["roll_deg"], c["pitch_deg"],
                 props=(("CallSign", callsign), *props), removed_s=removed_s)


def point_track(c: Mapping[str, np.ndarray], object_id: int, name: str, color: str,
                removed_s: float | None = None) -> Track:
    return Track(object_id, name, MARKER, color, c["time_s"], c["leader_north_m"], c["leader_east_m"],
                 c["leader_alt_m"], c["leader_course_deg"], removed_s=removed_s)


def run_recording(scenario, columns: Sequence[str], data: np.ndarray, versions: Mapping[str, Any],
                  divergence: tuple[float, str] | None = None) -> str:
    """The recording of a plain run: its UAV and its tracked point, gusts and divergence."""
    c = _cols(columns, data)
    t = c["time_s"]
    t_end = float(t[-1]) if len(t) else 0.0
    marks = gust_bookmarks(scenario, t_end)
    if divergence is not None:
        marks.append(Bookmark(divergence[0], f"diverged at {divergence[0]:.2f} s: {divergence[1]}"))
    tracks = [uav_track(c, UAV_ID, scenario.aircraft, "UAV"), point_track(c, POINT_ID, "tracked point", "Orange")]
    return acmi_text(scenario.name, scenario.origin.lat_deg, scenario.origin.lon_deg, data_source(versions),
                     tracks, marks, comments=f"controller {scenario.controller.type}")


def formation_recording(scenario, leader: Mapping[str, np.ndarray], followers: Sequence[tuple[str, Sequence[str],
                        np.ndarray, tuple[float, str] | None]], versions: Mapping[str, Any],
                        divergence: tuple[float, str] | None = None) -> str:
    """The recording of a formation: the leader (``leader.csv``'s columns), and per follower
    ``(name, columns, data, divergence)``: the aircraft and its slot point; gusts, link losses,
    divergences."""
    rate = scenario.controller_rate_hz
    group = ("Group", scenario.name)
    lt = np.asarray(leader["time_s"])
    t_end = float(lt[-1]) if len(lt) else 0.0
    if scenario.leader.type == "aircraft":
        lead_name, lead_type = scenario.leader.aircraft or scenario.aircraft, AIRCRAFT
    else:
        lead_name, lead_type = "leader (virtual point)", MARKER
    tracks = [Track(LEADER_ID, lead_name, lead_type, "Orange", lt, leader["north_m"], leader["east_m"],
                    leader["alt_m"], leader["course_deg"], props=(("CallSign", "leader"), group, ("Slot", "0")))]
    marks = gust_bookmarks(scenario, t_end)
    if divergence is not None:
        marks.append(Bookmark(divergence[0], f"diverged at {divergence[0]:.2f} s: {divergence[1]}"))
    for i, (name, columns, data, div) in enumerate(followers):
        c = _cols(columns, data)
        gone = _end(c["time_s"], div is not None, rate)
        f = scenario.followers[i]
        tracks.append(uav_track(c, UAV_ID + i, f.aircraft, name, (group, ("Slot", str(i + 1))), gone))
        tracks.append(point_track(c, POINT_ID + i, f"slot of {name}", "Cyan", gone))
        if "link_age_s" in c:
            link = f.datalink or scenario.formation.datalink
            sends = send_updates(len(c["time_s"]), link.rate_hz, rate)
            lost = lost_messages(c["time_s"], c["link_age_s"], link.rate_hz, link.latency_s, rate)
            marks += dropout_bookmarks(name, lost, sends, rate)
    return acmi_text(scenario.name, scenario.origin.lat_deg, scenario.origin.lon_deg, data_source(versions),
                     tracks, marks, comments=f"formation of {len(followers)} followers")


def _divergence(run) -> tuple[float, str] | None:
    d = run.divergence
    return None if d is None else (d.time_s, d.cause)


def result_recording(result) -> str:
    """The recording of a :class:`~harness.sim.loop.RunResult` or a formation's result."""
    if getattr(result, "followers", None):
        leader = {c: result.leader[c].to_numpy() for c in result.leader.columns}
        followers = [(name, r.columns, r.data, _divergence(r)) for name, r in zip(result.names, result.followers)]
        return formation_recording(result.scenario, leader, followers, result.versions, _divergence(result))
    return run_recording(result.scenario, result.columns, result.data, result.versions, _divergence(result))


# --- from a finished run's files ---------------------------------------------------------------
#
# A run's files are read as what aapf-run wrote, or refused: every check below raises
# RunFilesError, one line naming the file and what is wrong (a line or row, a column, a value),
# before anything is written, so a corrupt folder never becomes half a recording.

SUMMARY_MAX_BYTES = 16 << 20
"""A summary.json larger than this is not one aapf-run wrote (a formation's is a few kB)."""
POSITION_MAX_M = 2.0e7
"""A finite position beyond this many metres from the origin is off the globe (half the
meridian is 2.0e7 m; a day at 100 m/s is 8.6e6 m)."""
TIME_TOL_S = 1e-6
"""``time_s`` may pass the scenario's duration by this much (a CSV keeps nine digits)."""
RUN_COLUMNS = ("time_s", "uav_north_m", "uav_east_m", "uav_alt_m", "heading_deg", "roll_deg", "pitch_deg",
               "leader_north_m", "leader_east_m", "leader_alt_m", "leader_course_deg")
"""The time series' columns a recording reads (a follower's may add ``link_age_s``)."""
LEADER_COLUMNS = ("time_s", "north_m", "east_m", "alt_m", "course_deg")
"""A formation's ``leader.csv`` columns a recording reads."""
_POSITIONS = frozenset({"uav_north_m", "uav_east_m", "uav_alt_m", "leader_north_m", "leader_east_m",
                        "leader_alt_m", "north_m", "east_m", "alt_m"})


class RunFilesError(ValueError):
    """A run file that is not what aapf-run writes; ``str()`` is one line naming the file."""


def _shown(path: Path) -> str:
    return repr(str(path))


def _value(text: object) -> str:
    s = repr(text)
    return s if len(s) <= 40 else s[:37] + "..."


def _json_kind(value: object) -> str:
    if isinstance(value, bool) or value is None:
        return json.dumps(value)
    return {dict: "an object", list: "a list", str: "a string", int: "a number", float: "a number"}.get(
        type(value), type(value).__name__)


def read_summary(path: Path) -> dict[str, Any]:
    """A run's ``summary.json`` as a JSON object (RunFilesError otherwise)."""
    try:
        with open(path, "rb") as f:
            raw = f.read(SUMMARY_MAX_BYTES + 1)
    except FileNotFoundError:
        raise FileNotFoundError(f"no summary.json in {_shown(path.parent)}: not a run folder") from None
    except OSError as err:
        raise RunFilesError(f"{_shown(path)}: cannot read ({err.strerror})") from None
    if len(raw) > SUMMARY_MAX_BYTES:
        raise RunFilesError(f"{_shown(path)}: larger than {SUMMARY_MAX_BYTES >> 20} MiB, not a summary aapf-run wrote")
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as err:
        raise RunFilesError(f"{_shown(path)}: not UTF-8 text (byte {err.start + 1})") from None
    except json.JSONDecodeError as err:
        raise RunFilesError(f"{_shown(path)}: not JSON ({err.msg} at line {err.lineno} column {err.colno})") from None
    except (ValueError, RecursionError) as err:  # a 5000-digit integer; nesting deeper than the parser's stack
        reason = "nested too deeply" if isinstance(err, RecursionError) else str(err).split(";")[0]
        raise RunFilesError(f"{_shown(path)}: not JSON aapf-run wrote ({reason})") from None
    if not isinstance(data, dict):
        raise RunFilesError(f"{_shown(path)}: expected a JSON object, got {_json_kind(data)}")
    if "status" in data and not isinstance(data["status"], str):
        raise RunFilesError(f"{_shown(path)}: status: expected a string, got {_json_kind(data['status'])}")
    if data.get("status") == "diverged":
        at = data.get("diverged_at_s")
        if at is not None and (isinstance(at, bool) or not isinstance(at, (int, float)) or not math.isfinite(at)):
            raise RunFilesError(f"{_shown(path)}: diverged_at_s: expected a finite number or null, got {_value(at)}")
    versions = data.get("versions", {})
    if not isinstance(versions, dict) or not all(isinstance(v, (str, int, float)) for v in versions.values()):
        raise RunFilesError(f"{_shown(path)}: versions: expected an object of version strings, got "
                            f"{_json_kind(versions)}")
    return data


def _scenario_of(path: Path, summary: Mapping[str, Any]):
    from harness.config import ScenarioError, scenario_from_dict

    raw = summary.get("scenario")
    if raw is None:
        raise RunFilesError(f"{_shown(path)}: no scenario (aapf-run writes the validated scenario there)")
    if not isinstance(raw, dict) or not raw.get("name"):
        raise RunFilesError(f"{_shown(path)}: scenario: expected the scenario's object with its name, got "
                            f"{_json_kind(raw) if not isinstance(raw, dict) else 'one without a name'}")
    try:
        return scenario_from_dict(raw)
    except ScenarioError as err:
        raise RunFilesError(f"{_shown(path)}: scenario: {' '.join(str(err).split())}") from None


def _parse_csv(path: Path, raw: bytes) -> tuple[list[str], np.ndarray]:
    """A CSV as aapf-run writes it (harness/outputs/files.py): a header, then lines of exactly
    as many values, each ending in a line end; every value a number or empty (NaN)."""
    import io

    import pandas as pd

    if not raw.strip():
        raise RunFilesError(f"{_shown(path)}: empty (no header line)")
    lines = raw.split(b"\n")
    rest = lines.pop()  # what follows the last line end: nothing in a whole file
    if not lines:
        raise RunFilesError(f"{_shown(path)}: line 1 is cut (no line end after the header)")
    try:
        header = lines[0].rstrip(b"\r").decode("utf-8").split(",")
    except UnicodeDecodeError:
        raise RunFilesError(f"{_shown(path)}: line 1: the header is not UTF-8 text") from None
    n = len(header)
    for i, line in enumerate(lines[1:], start=2):
        if b'"' in line:
            raise RunFilesError(f"{_shown(path)}: line {i}: a quoted value (aapf-run writes only numbers)")
        got = line.count(b",") + 1
        if got != n:
            raise RunFilesError(f"{_shown(path)}: line {i} has {got} values, the header {n}")
    if rest:
        got = rest.count(b",") + 1
        values = f" ({got} of {n} values)" if got != n else ""
        raise RunFilesError(f"{_shown(path)}: line {len(lines) + 1} is cut{values}: the file ends mid-row, "
                            "without a line end")
    if len(lines) == 1:
        raise RunFilesError(f"{_shown(path)}: no rows after the header (an empty flight)")
    try:
        frame = pd.read_csv(io.BytesIO(raw))
    except (ValueError, pd.errors.ParserError) as err:
        raise RunFilesError(f"{_shown(path)}: not a CSV aapf-run wrote ({' '.join(str(err).split())})") from None
    if frame.shape != (len(lines) - 1, n):
        raise RunFilesError(f"{_shown(path)}: {frame.shape[0]} rows of {frame.shape[1]} values read from "
                            f"{len(lines) - 1} lines of {n}: not a CSV aapf-run wrote")
    return header, _numbers(path, header, frame, first_line=2)


def _numbers(path: Path, header: Sequence[str], frame, first_line: int) -> np.ndarray:
    """The frame as floats, or the first value that is not a number (its line or row, its column)."""
    where = "line" if first_line == 2 else "row"
    for j, name in enumerate(header):
        col = frame.iloc[:, j]
        if col.dtype.kind in "fiu":
            continue
        for k, v in enumerate(col.tolist()):
            try:
                float(v)
            except (TypeError, ValueError):
                raise RunFilesError(f"{_shown(path)}: {where} {k + first_line}, column {name!r}: not a number, "
                                    f"got {_value(v)}") from None
        if col.dtype.kind == "b":
            raise RunFilesError(f"{_shown(path)}: column {name!r}: true/false values, not numbers")
    try:
        return frame.to_numpy(dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise RunFilesError(f"{_shown(path)}: not numbers ({' '.join(str(err).split())})") from None


def _parse_parquet(path: Path) -> tuple[list[str], np.ndarray]:
    import pandas as pd

    try:
        frame = pd.read_parquet(path)
    except Exception as err:  # pyarrow's errors have no common base but Exception
        reason = " ".join(str(err).split()) or type(err).__name__
        raise RunFilesError(f"{_shown(path)}: not a Parquet file aapf-run wrote ({reason[:160]})") from None
    header = [str(c) for c in frame.columns]
    if len(frame) == 0:
        raise RunFilesError(f"{_shown(path)}: no rows (an empty flight)")
    return header, _numbers(path, header, frame, first_line=1)


def read_table(folder: Path, stem: str = "timeseries", required: Sequence[str] = RUN_COLUMNS,
               end_s: float = math.inf) -> tuple[list[str], np.ndarray]:
    """``<stem>.parquet`` or ``<stem>.csv`` of a run folder as (columns, float array), every value
    as written (pandas parses a CSV number to the float nearest its text, as float() does);
    RunFilesError for a file that is not whole (the checks of :func:`_parse_csv`), a column
    missing or twice, a value that is not a number, a time that is not finite, increasing and
    within 0 .. ``end_s``, a position off the globe."""
    parquet, csv = folder / f"{stem}.parquet", folder / f"{stem}.csv"
    if parquet.is_file():
        path = parquet
        columns, data = _parse_parquet(parquet)
        where, first = "row", 1
    elif csv.is_file():
        path = csv
        try:
            raw = csv.read_bytes()
        except OSError as err:
            raise RunFilesError(f"{_shown(csv)}: cannot read ({err.strerror})") from None
        columns, data = _parse_csv(csv, raw)
        where, first = "line", 2
    else:
        raise FileNotFoundError(f"no {stem}.csv or {stem}.parquet in {str(folder)!r}")
    seen: set[str] = set()
    for c in columns:
        if c in seen:
            raise RunFilesError(f"{_shown(path)}: column {c!r} appears twice in the header")
        seen.add(c)
    for c in required:
        if c not in seen:
            raise RunFilesError(f"{_shown(path)}: no column {c!r} (aapf-run writes it)")
    t = data[:, columns.index("time_s")]
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        k = int(bad[0])
        raise RunFilesError(f"{_shown(path)}: {where} {k + first}, time_s: not a finite number, "
                            f"got {float(t[k])!r}")
    if t[0] < 0.0:
        raise RunFilesError(f"{_shown(path)}: {where} {first}, time_s: before the flight's start (0 s), "
                            f"got {float(t[0])!r}")
    late = np.flatnonzero(t > end_s + TIME_TOL_S)
    if late.size:
        k = int(late[0])
        raise RunFilesError(f"{_shown(path)}: {where} {k + first}, time_s: past the flight's end "
                            f"(duration_s {end_s:g}), got {float(t[k])!r}")
    back = np.flatnonzero(np.diff(t) <= 0.0)
    if back.size:
        k = int(back[0]) + 1
        raise RunFilesError(f"{_shown(path)}: {where} {k + first}, time_s: does not increase "
                            f"({float(t[k])!r} after {float(t[k - 1])!r})")
    for j, c in enumerate(columns):
        if c in _POSITIONS:
            v = data[:, j]
            far = np.flatnonzero(np.isfinite(v) & (np.abs(v) > POSITION_MAX_M))
            if far.size:
                k = int(far[0])
                raise RunFilesError(f"{_shown(path)}: {where} {k + first}, column {c!r}: {float(v[k])!r} m is off the "
                                    f"globe (at most {POSITION_MAX_M:g} m from the origin)")
    return columns, data


def _check_flight(folder: Path, stem: str, columns: Sequence[str], data: np.ndarray, scenario,
                  summary: Mapping[str, Any]) -> None:
    """The rows a flight of ``scenario`` logs: one per controller update, all of them unless
    the run diverged."""
    path = folder / (f"{stem}.parquet" if (folder / f"{stem}.parquet").is_file() else f"{stem}.csv")
    t = data[:, list(columns).index("time_s")]
    n, want = len(t), scenario.n_updates
    flown = f"{scenario.duration_s:g} s at {scenario.controller_rate_hz:g} Hz, {want} updates"
    if n > want:
        raise RunFilesError(f"{_shown(path)}: {n} rows, more than the flight's ({flown})")
    if n < want and summary.get("status") not in ("diverged", "error"):
        raise RunFilesError(f"{_shown(path)}: {n} rows of the flight's {want} ({flown}), and summary.json says "
                            f"it did not diverge: the file is incomplete")


def _file_divergence(summary: Mapping[str, Any]) -> tuple[float, str] | None:
    if summary.get("status") != "diverged":
        return None
    at = summary.get("diverged_at_s")
    return (float(at) if at is not None else math.nan, str(summary.get("cause", "")))


def _followers(path: Path, summary: Mapping[str, Any], scenario) -> list[tuple[str, str]]:
    """A formation summary's ``followers``: (name, folder) each, one per follower of the scenario,
    each folder a ``follower_<i>`` inside the run folder."""
    import re

    entries = summary.get("followers")
    if not isinstance(entries, list) or len(entries) != len(scenario.followers):
        got = f"{len(entries)} entries" if isinstance(entries, list) else _json_kind(entries)
        raise RunFilesError(f"{_shown(path)}: followers: expected a list of the scenario's "
                            f"{len(scenario.followers)} followers, got {got}")
    out = []
    for i, f in enumerate(entries):
        folder = f.get("folder") if isinstance(f, dict) else None
        name = f.get("name") if isinstance(f, dict) else None
        if not isinstance(folder, str) or not re.fullmatch(r"follower_[0-9]{1,3}", folder, flags=re.ASCII):
            raise RunFilesError(f"{_shown(path)}: followers.{i}.folder: expected follower_<i>, got {_value(folder)}")
        if not isinstance(name, str) or not name:
            raise RunFilesError(f"{_shown(path)}: followers.{i}.name: expected a name, got {_value(name)}")
        out.append((name, folder))
    return out


def folder_recording(folder: Path) -> str:
    """The recording of a finished run folder (``aapf-run``'s files: ``summary.json`` and the time
    series, or a formation's ``leader.csv`` and ``follower_<i>/``); RunFilesError (one line) for
    a file that is not what aapf-run writes, FileNotFoundError for one that is missing."""
    folder = Path(folder)
    summary_path = folder / "summary.json"
    if not summary_path.is_file():
        raise FileNotFoundError(f"no summary.json in {str(folder)!r}: not a run folder")
    summary = read_summary(summary_path)
    scenario = _scenario_of(summary_path, summary)
    versions = summary.get("versions", {})
    if scenario.followers:
        entries = _followers(summary_path, summary, scenario)
        lcols, ldata = read_table(folder, "leader", LEADER_COLUMNS, scenario.duration_s)
        _check_flight(folder, "leader", lcols, ldata, scenario, summary)
        followers = []
        for name, sub_name in entries:
            sub = folder / sub_name
            fsum_path = sub / "summary.json"
            if not fsum_path.is_file():
                raise FileNotFoundError(f"no summary.json in {str(sub)!r}: not a follower's folder")
            fsum = read_summary(fsum_path)
            columns, data = read_table(sub, end_s=scenario.duration_s)
            _check_flight(sub, "timeseries", columns, data, scenario, fsum)
            followers.append((name, columns, data, _file_divergence(fsum)))
        return formation_recording(scenario, _cols(lcols, ldata), followers, versions, _file_divergence(summary))
    columns, data = read_table(folder, end_s=scenario.duration_s)
    _check_flight(folder, "timeseries", columns, data, scenario, summary)
    return run_recording(scenario, columns, data, versions, _file_divergence(summary))
