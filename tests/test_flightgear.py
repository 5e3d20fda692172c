"""FlightGear live view (``aapf-run --flightgear HOST:PORT``) and ``--realtime`` pacing.

A UDP listener on the loopback receives what JSBSim's own FlightGear output sends during a
short flight on the real model and decodes every packet with FlightGear's FDM packet
definition as the flightgear-python package (PyPI) declares it (FGNetFDM version 24, network
byte order), then holds version, position and attitude to the run's time series.

Packets go out every 2nd simulation step (60 Hz at 120 Hz) and the time series holds every 3rd
(the 40 Hz controller updates), so every 3rd packet is the state of a row (6 steps apart both
ways) and the others lie between two rows: a packet is within one step's travel of its
nearest row (15 m/s / 120 Hz = 0.125 m; bound 0.2 m), and those that coincide agree to the
precision of the packet (latitude and longitude as doubles; angles as 32-bit floats, 1e-6 rad).
"""

from __future__ import annotations

import argparse
import math
import socket
import threading

import numpy as np
import pytest

from harness import api
from harness.backends.flightgear import Target, output_directive, parse_target
from harness.backends.realtime import RealTimePacing
from harness.cli import replay, run as run_cli
from harness.core.geodesy import metres_per_degree
from harness.sim.loop import make_backend

fdm_v24 = pytest.importorskip("flightgear_python.fdm_v24")

DURATION_S = 3.0


class Listener:
    """Collects UDP datagrams on 127.0.0.1 in a thread until stopped."""

    def __init__(self) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        # the flight sends as fast as JSBSim steps; a large buffer keeps what a starved thread
        # has not read yet on a loaded machine (the kernel caps it at net.core.rmem_max)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.packets: list[bytes] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                self.packets.append(self.sock.recv(4096))
            except TimeoutError:
                continue

    def stop(self) -> list[bytes]:
        self._stop.set()
        self._thread.join(timeout=5)
        self.sock.setblocking(False)
        while True:  # what arrived but the thread had not read when told to stop
            try:
                self.packets.append(self.sock.recv(4096))
            except BlockingIOError:
                break
        self.sock.close()
        return self.packets


def _args(**kw) -> argparse.Namespace:
    return argparse.Namespace(**{"flightgear": None, "realtime": None, "acmi": None, **kw})


@pytest.fixture(scope="module")
def streamed():
    sc = api.load("scenarios/lateral.yaml", {"duration_s": DURATION_S, "gusts": []})
    listener = Listener()
    backend = replay.attach(make_backend(sc), _args(flightgear=f"127.0.0.1:{listener.port}"))
    result = api.run(sc, backend=backend)
    packets = listener.stop()
    plain = api.run(sc)
    return sc, result, plain, packets


def test_streaming_changes_nothing_in_the_flight(streamed) -> None:
    _, result, plain, _ = streamed
    assert np.array_equal(result.data, plain.data, equal_nan=True)


def test_packets_decode_against_the_time_series(streamed) -> None:
    sc, result, _, packets = streamed
    steps = int(round(DURATION_S * sc.sim_rate_hz))  # the flight's steps; one packet every 2nd
    assert abs(len(packets) - steps // 2) <= 1, len(packets)
    decoded = [fdm_v24.fdm_struct.parse(p) for p in packets]
    assert {d.version for d in decoded} == {24} and {len(p) for p in packets} == {fdm_v24.fdm_struct.sizeof()}
    m_lat, m_lon = metres_per_degree(sc.origin.lat_deg)
    north = np.array([(math.degrees(d.lat_rad) - sc.origin.lat_deg) * m_lat for d in decoded])
    east = np.array([(math.degrees(d.lon_rad) - sc.origin.lon_deg) * m_lon for d in decoded])
    alt = np.array([d.alt_m for d in decoded])
    ts = result.timeseries
    rows = np.hypot(north[:, None] - ts["uav_north_m"].to_numpy()[None, :],
                    east[:, None] - ts["uav_east_m"].to_numpy()[None, :])
    nearest, gap = rows.argmin(axis=1), rows.min(axis=1)
    assert gap.max() < 0.2, gap.max()  # within one step's travel of a row
    same = gap < 1e-6
    assert same.sum() >= len(packets) // 3 - 1  # every 3rd packet is a row's state
    k = nearest[same]
    assert np.abs(alt[same] - ts["uav_alt_m"].to_numpy()[k]).max() < 1e-6
    for field, col in (("phi_rad", "roll_deg"), ("theta_rad", "pitch_deg"), ("psi_rad", "heading_deg")):
        got = np.array([getattr(d, field) for d, s in zip(decoded, same) if s])
        want = np.radians(ts[col].to_numpy()[k])
        diff = np.angle(np.exp(1j * (got - want)))  # heading wraps at 2 pi
        assert np.abs(diff).max() < 1e-6, field
    assert np.all(np.diff(nearest) >= 0)  # in flight order


def test_aapf_run_streams_and_paces(tmp_path, capsys) -> None:
    import yaml

    raw = yaml.safe_load(open("scenarios/lateral.yaml", encoding="utf-8"))
    yml = tmp_path / "short.yaml"
    yml.write_text(yaml.safe_dump({**raw, "duration_s": 1, "gusts": [], "expect": {}}))
    listener = Listener()
    code = run_cli.main([str(yml), "--out", str(tmp_path / "r"), "--no-plots", "--quiet",
                         "--flightgear", f"127.0.0.1:{listener.port}", "--realtime", "50"])
    packets = listener.stop()
    assert code == 0, capsys.readouterr().err
    assert abs(len(packets) - 60) <= 1  # 1 s at 60 packets per simulated second
    assert {fdm_v24.fdm_struct.parse(p).version for p in packets} == {24}


def test_bad_flightgear_input_is_one_line(tmp_path, capsys) -> None:
    for text in ("localhost", "host:0", "host:99999", ":5500", "no-such-host.invalid:5500"):
        with pytest.raises(ValueError):
            parse_target(text)
    assert parse_target("127.0.0.1:5500") == Target("127.0.0.1", 5500)
    with pytest.raises(ValueError, match="IPv4 only"):  # JSBSim's socket output cannot send there
        parse_target("[::1]:5500")
    assert 'name="a&amp;b"' in output_directive(Target("a&b", 1))
    cases = (("--flightgear", "nohost"), ("--flightgear", "127.0.0.1:5500", "--set", "backend.type=point_mass"),
             ("--realtime", "0"), ("--realtime", "-1"))
    for extra in cases:
        try:
            code = run_cli.main(["scenarios/lateral.yaml", "--out", str(tmp_path / "x"), *extra])
        except SystemExit as exc:  # argparse's own check of the value
            code = exc.code
        assert code == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith(("aapf-run: error: --", "aapf-run: error: argument --")), err
    assert run_cli.main(["scenarios/formation_v.yaml", "--out", str(tmp_path / "f"), "--flightgear",
                         "127.0.0.1:5500"]) == 2
    assert "a formation has several" in capsys.readouterr().err
    assert not (tmp_path / "x").exists() and not (tmp_path / "f").exists()


class _FakeClock:
    def __init__(self) -> None:
        self.now = 100.0
        self.slept: list[float] = []

    def clock(self) -> float:
        return self.now

    def sleep(self, s: float) -> None:
        self.slept.append(s)
        self.now += s


@pytest.mark.parametrize("factor", [1.0, 4.0])
def test_realtime_paces_the_flight_and_changes_none_of_it(factor) -> None:
    sc = api.load("scenarios/lateral.yaml", {"duration_s": 2, "gusts": [], "backend.type": "point_mass"})
    fake = _FakeClock()
    paced = RealTimePacing(make_backend(sc), factor, clock=fake.clock, sleep=fake.sleep)
    result = api.run(sc, backend=paced)
    assert np.array_equal(result.data, api.run(sc).data, equal_nan=True)
    steps = (sc.n_updates - 1) * sc.steps_per_update  # the loop steps between updates, not after the last
    # a model that costs no time: one sleep per step, dt / factor each, the flight in duration / factor
    assert len(fake.slept) == steps
    assert fake.now - 100.0 == pytest.approx(steps / sc.sim_rate_hz / factor, rel=1e-12)


def test_realtime_never_waits_for_a_slow_model() -> None:
    fake = _FakeClock()
    sc = api.load("scenarios/lateral.yaml", {"duration_s": 1, "gusts": [], "backend.type": "point_mass"})
    inner = make_backend(sc)
    slow_step = inner.step

    def step() -> None:  # each step costs twice its simulated time
        slow_step()
        fake.now += 2.0 * inner.dt_s

    inner.step = step  # type: ignore[method-assign]
    paced = RealTimePacing(inner, 1.0, clock=fake.clock, sleep=fake.sleep)
    api.run(sc, backend=paced)
    assert fake.slept == []
    with pytest.raises(ValueError):
        RealTimePacing(inner, 0.0)
