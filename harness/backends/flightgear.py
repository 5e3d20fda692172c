"""Live view in FlightGear through JSBSim's own FlightGear output (no jsbsim import here).

JSBSim can send FlightGear's native FDM packet (``FGNetFDM``, version 24: position, attitude,
velocities, surfaces; network byte order) over UDP from an ``<output type="FLIGHTGEAR">``
element, which a program attaches with ``FGFDMExec.set_output_directive(file)``. FlightGear
started with ``--fdm=null --native-fdm=socket,in,<rate>,,<port>,udp`` draws the aircraft
where the packets put it. :func:`output_directive` writes that element;
``JSBSimBackend.stream_flightgear`` attaches it (harness/backends/jsbsim.py).

JSBSim reports every packet it could not send (``Socket error in Send - UDP data sending:
Connection refused`` when nothing listens on the port, about 30 lines per simulated second)
from C++ on the process's standard output, file descriptor 1. :func:`send_errors_counted`
takes file descriptor 1 for the flight, counts those lines, passes every other byte through
in order, and ends with one line that sums them up.
"""

from __future__ import annotations

import contextlib
import ipaddress
import os
import re
import select
import socket
import sys
import threading
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

PACKET_RATE_HZ = 60.0
"""Packets per simulated second (JSBSim sends on whole steps: every 2nd at 120 Hz)."""


@dataclass(frozen=True)
class Target:
    """Where the packets go: a host FlightGear listens on (UDP) and its port."""

    host: str
    port: int


HOST_CHARS = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.-_")
"""What a host may hold: JSBSim cuts its output's name at the first ``:`` and reads the
protocol and port from a ``/``, and hands the rest to getaddrinfo unencoded (no IDN)."""
_NUMERIC = frozenset("+-.0123456789Ee")
"""JSBSim's ``is_number``: a host of these characters only is resolved as a number."""


def parse_target(text: str) -> Target:
    """``HOST:PORT`` that JSBSim's socket output can send to; ValueError with a one-line reason.

    JSBSim's FGOutputSocket resolves the host as ``FGfdmSocket`` does: ``getaddrinfo`` with
    ``AF_INET`` only (numeric when the host looks like a number, else ``AI_ADDRCONFIG``), then
    ``connect`` a UDP socket to the first address; the same is done here, so that a target
    it cannot reach (an IPv6 address, a name without an IPv4 address, a broadcast address,
    which needs ``SO_BROADCAST``, which it does not set) is refused before the flight instead
    of sending nothing. Multicast addresses connect and are sent to."""
    text = str(text)
    host, sep, port = text.rpartition(":")
    if ":" in host or host.startswith("["):
        raise ValueError(f"JSBSim's socket output is IPv4 only: give an IPv4 address or a host name, got {text!r}")
    if not sep or not port:
        raise ValueError(f"expected HOST:PORT with a port in 1..65535, got {text!r}")
    if not (port.isascii() and port.isdigit()) or len(port) > 5 or not 0 < int(port) < 65536:
        raise ValueError(f"expected a port of ASCII digits in 1..65535, got {port!r}")
    if not host:
        raise ValueError(f"expected HOST:PORT with a host before the ':', got {text!r}")
    if len(host) > 253 or not set(host) <= HOST_CHARS:
        raise ValueError(f"expected a host name of ASCII letters, digits, '.', '-' and '_' (an IDN in its "
                         f"xn-- form), or an IPv4 address, got {host!r}")
    numeric = set(host) <= _NUMERIC
    flags = socket.AI_NUMERICHOST if numeric else socket.AI_ADDRCONFIG
    try:
        found = socket.getaddrinfo(host, None, socket.AF_INET, socket.SOCK_DGRAM, 0, flags)
    except (OSError, UnicodeError) as err:
        why = getattr(err, "strerror", None) or err
        what = "is not an IPv4 address" if numeric else "has no IPv4 address"
        raise ValueError(f"host {host!r} {what} ({why}; JSBSim's socket output is IPv4 only)") from None
    address = found[0][4][0]
    if ipaddress.IPv4Address(address) == ipaddress.IPv4Address("255.255.255.255"):
        raise ValueError(f"JSBSim's socket output cannot send to the broadcast address {address} "
                         "(it does not set SO_BROADCAST); give FlightGear's own address")
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        probe.connect((address, int(port)))  # UDP: nothing is sent, the route is checked
    except PermissionError:
        raise ValueError(f"JSBSim's socket output cannot send to {address} (a broadcast address: it does not set "
                         "SO_BROADCAST); give FlightGear's own address") from None
    except OSError as err:
        raise ValueError(f"JSBSim's socket output cannot reach {address}:{port} ({err.strerror})") from None
    finally:
        probe.close()
    return Target(host, int(port))


def output_directive(target: Target, rate_hz: float = PACKET_RATE_HZ) -> str:
    """The JSBSim output directive (XML) that sends FGNetFDM packets to ``target``."""
    return ('<?xml version="1.0"?>\n'
            f'<output name={quoteattr(target.host)} type="FLIGHTGEAR" port="{target.port}" protocol="UDP" '
            f'rate="{rate_hz:g}"/>\n')


SEND_ERROR = re.compile(rb"Socket error in Send\b[^\n]*?: (?P<reason>[^\n]*?)\r?")
"""A line JSBSim's ``FGfdmSocket`` prints for each packet it could not send, and why."""


def summary_line(target: Target, counts: Counter[str]) -> str | None:
    """One line for the packets JSBSim could not send to ``target`` (None: it sent them all)."""
    where = f"{target.host}:{target.port}"
    parts = []
    for reason, n in counts.most_common():
        if reason == "Connection refused":
            parts.append(f"{n} packets refused by {where} (nothing listening?)")
        else:
            parts.append(f"{n} packets not sent to {where} ({reason})")
    return f"--flightgear: {'; '.join(parts)}" if parts else None


def _write_all(fd: int, data: bytes) -> None:
    with contextlib.suppress(OSError):  # a closed standard output (| head): what it would have lost
        while data:
            data = data[os.write(fd, data):]


def _forward(read_fd: int, out_fd: int, counts: Counter[str], done: threading.Event) -> None:
    """Lines from ``read_fd`` to ``out_fd``, in order, but JSBSim's send errors (counted); until
    ``done`` is set and nothing is left to read (a child process may still hold the pipe open,
    so the end is not waited for)."""
    pending = b""
    while True:
        ready, _, _ = select.select([read_fd], [], [], 0.05)
        if not ready:
            if done.is_set():
                break
            continue
        chunk = os.read(read_fd, 1 << 16)
        if not chunk:
            break
        *lines, pending = (pending + chunk).split(b"\n")
        kept = []
        for line in lines:
            m = SEND_ERROR.fullmatch(line)
            if m:
                counts[m.group("reason").decode("utf-8", "replace").strip()] += 1
            else:
                kept.append(line + b"\n")
        _write_all(out_fd, b"".join(kept))
    m = SEND_ERROR.fullmatch(pending) if pending else None
    if m:
        counts[m.group("reason").decode("utf-8", "replace").strip()] += 1
    elif pending:
        _write_all(out_fd, pending)


def _flush_stdout() -> None:
    with contextlib.suppress(OSError, ValueError, AttributeError):
        sys.stdout.flush()
    with contextlib.suppress(OSError, AttributeError):
        import ctypes

        ctypes.CDLL(None).fflush(None)  # C and C++ (synced with C stdio) buffers, before fd 1 moves


@contextlib.contextmanager
def send_errors_counted(target: Target, report: Callable[[str], None]) -> Iterator[Counter[str]]:
    """For the block, file descriptor 1 goes through a pipe: JSBSim's per-packet send errors
    are counted (by reason), everything else is written on to the real standard output as it
    comes, in order; at the end (a failure and Ctrl-C too) the pipe is drained and
    ``report`` gets :func:`summary_line`, if any packet was not sent."""
    counts: Counter[str] = Counter()
    if os.name != "posix":  # select() on pipes, and JSBSim's messages, as on Linux and macOS
        yield counts
        return
    _flush_stdout()
    try:
        saved = os.dup(1)
    except OSError:  # no standard output at all: nothing to flood
        yield counts
        return
    read_fd, write_fd = os.pipe()
    os.dup2(write_fd, 1)
    os.close(write_fd)
    done = threading.Event()
    thread = threading.Thread(target=_forward, args=(read_fd, saved, counts, done), daemon=True,
                              name="flightgear-stdout")
    thread.start()
    try:
        yield counts
    finally:
        _flush_stdout()
        os.dup2(saved, 1)  # the pipe's last writer in this process: what is in it is all there is
        done.set()
        thread.join()
        os.close(read_fd)
        os.close(saved)
        line = summary_line(target, counts)
        if line is not None:
            report(line)
