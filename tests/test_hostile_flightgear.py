"""Hostile input to ``aapf-run --flightgear HOST:PORT``: only targets JSBSim's socket output can
send to are accepted (IPv4, as its FGfdmSocket resolves and connects them), and JSBSim's
per-packet "Socket error in Send" lines on standard output are counted and summed up in one
line at the end of the flight instead of flooding it, with everything else passed through in
order, a failed flight's output included."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
import yaml

from harness.backends.flightgear import Target, parse_target
from harness.cli import run as run_cli

PY = sys.executable
ROOT = Path(__file__).resolve().parent.parent
NOISE = b"Socket error in Send - UDP data sending: Connection refused\n"


@pytest.mark.parametrize("text,needle", [
    ("[::1]:5550", "JSBSim's socket output is IPv4 only: give an IPv4 address or a host name, got '[::1]:5550'"),
    ("::1:5550", "IPv4 only"),
    ("[127.0.0.1]:5550", "IPv4 only"),
    ("255.255.255.255:5550", "cannot send to the broadcast address 255.255.255.255 (it does not set SO_BROADCAST)"),
    ("localhost:\u0665\u0665\u0665\u0660",  # Arabic-Indic 5550: int() reads it, JSBSim's atoi does not
     "expected a port of ASCII digits in 1..65535, got '\u0665\u0665\u0665\u0660'"),
    ("localhost:\u00b2", "expected a port of ASCII digits"),
    ("localhost:+5550", "expected a port of ASCII digits"),
    ("localhost:0", "in 1..65535, got '0'"),
    ("localhost:65536", "in 1..65535, got '65536'"),
    ("localhost:" + "9" * 5000, "in 1..65535"),
    ("localhost:", "expected HOST:PORT"),
    ("localhost", "expected HOST:PORT"),
    (":5550", "a host before the ':'"),
    ("l\u043ecalhost:5550", "a host name of ASCII letters, digits"),
    ("a/b:5550", "a host name of ASCII letters, digits"),
    ("a b:5550", "a host name of ASCII letters, digits"),
    ("999.1.1.1:5550", "host '999.1.1.1' is not an IPv4 address"),
    ("no-such-host.invalid:5550", "host 'no-such-host.invalid' has no IPv4 address"),
])
def test_a_target_jsbsim_cannot_send_to_is_refused(text, needle):
    with pytest.raises(ValueError) as info:
        parse_target(text)
    assert needle in str(info.value) and "\n" not in str(info.value), str(info.value)


@pytest.mark.parametrize("text,want", [
    ("127.0.0.1:5550", Target("127.0.0.1", 5550)), ("localhost:5550", Target("localhost", 5550)),
    ("224.0.0.1:5550", Target("224.0.0.1", 5550)),  # multicast: JSBSim connects and sends
    ("127.0.0.1:1", Target("127.0.0.1", 1)), ("127.0.0.1:65535", Target("127.0.0.1", 65535)),
    ("127.0.0.1:05550", Target("127.0.0.1", 5550)),
])
def test_targets_jsbsim_reaches_are_kept(text, want):
    assert parse_target(text) == want


def test_aapf_run_refuses_an_ipv6_target_before_the_flight(tmp_path, capsys):
    assert run_cli.main(["scenarios/lateral.yaml", "--out", str(tmp_path / "r"), "--flightgear", "[::1]:5550"]) == 2
    err = capsys.readouterr().err
    assert err == ("aapf-run: error: --flightgear: JSBSim's socket output is IPv4 only: give an IPv4 address or "
                   "a host name, got '[::1]:5550'\n"), err
    assert not (tmp_path / "r").exists()


def _closed_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def test_refused_packets_are_one_line_at_the_end_and_the_output_stays(tmp_path):
    raw = yaml.safe_load((ROOT / "scenarios" / "lateral.yaml").read_text(encoding="utf-8"))
    yml = tmp_path / "short.yaml"
    yml.write_text(yaml.safe_dump({**raw, "duration_s": 1, "gusts": [], "expect": {}}))
    port = _closed_port()
    for quiet in ([], ["--quiet"]):
        out = tmp_path / f"r{len(quiet)}"
        proc = subprocess.run([PY, "-m", "harness.cli.run", str(yml), "--out", str(out), "--no-plots", *quiet,
                               "--flightgear", f"127.0.0.1:{port}"], capture_output=True, text=True,
                              env={**os.environ, "PYTHONPATH": str(ROOT)}, cwd=ROOT, timeout=600)
        assert proc.returncode == 0, proc.stderr
        assert "Socket error" not in proc.stdout and "Socket error" not in proc.stderr, proc.stdout
        lines = [ln for ln in proc.stderr.splitlines() if "--flightgear" in ln]
        assert len(lines) == 1, proc.stderr
        head, _, tail = lines[0].partition(" packets refused by ")
        assert head.startswith("aapf-run: --flightgear: ") and int(head.rsplit(" ", 1)[1]) >= 10, lines
        assert tail == f"127.0.0.1:{port} (nothing listening?)", lines
        if quiet:
            assert proc.stdout == ""
        else:  # aapf-run's own lines, all of them, in their order
            words = ["figure", "regime: ", "status: ok", f"wrote {out}/", "flew 1.0 s"]
            at = [proc.stdout.find(w) for w in words]
            assert -1 not in at and at == sorted(at), proc.stdout


def test_every_other_byte_passes_in_order_and_a_failure_loses_none(capfd):
    from harness.backends.flightgear import send_errors_counted

    reports: list[str] = []
    print("before", flush=True)
    with pytest.raises(RuntimeError, match="the flight failed"):
        with send_errors_counted(Target("127.0.0.1", 5550), reports.append) as counts:
            os.write(1, b"JSBSim: one\n")
            os.write(1, NOISE * 5000)  # far more than a pipe holds: the reader keeps up
            print("python line", flush=True)
            os.write(1, b"Socket error in Send - UDP data sending: Network is unreachable\nJSBSim: two\n")
            os.write(1, NOISE + b"no line end")
            raise RuntimeError("the flight failed")
    print("after", flush=True)
    out = capfd.readouterr().out
    assert out == "before\nJSBSim: one\npython line\nJSBSim: two\nno line endafter\n", out
    assert counts == Counter({"Connection refused": 5001, "Network is unreachable": 1})
    assert reports == ["--flightgear: 5001 packets refused by 127.0.0.1:5550 (nothing listening?); "
                       "1 packets not sent to 127.0.0.1:5550 (Network is unreachable)"]


def test_a_flight_that_sent_every_packet_says_nothing(capfd):
    from harness.backends.flightgear import send_errors_counted, summary_line

    reports: list[str] = []
    with send_errors_counted(Target("localhost", 1), reports.append):
        os.write(1, b"ok\n")
    assert capfd.readouterr().out == "ok\n" and reports == []
    assert summary_line(Target("h", 1), Counter()) is None
