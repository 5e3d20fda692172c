"""``aapf-run``'s figures drawn off the critical path, in forked processes (POSIX).

The three PNGs cost several times the flight of a 100 s scenario: importing matplotlib and
pandas, then each figure's layout and rendering (docs/performance.md). None of it needs to
wait for anything but its data, so :func:`start` forks, before the flight, one process that
imports :mod:`harness.outputs.plots` while the parent flies, then splits in two: one draws
``field.png`` (it needs the scenario only) and then ``track.png``, the other ``errors.png``.
After the flight :meth:`Plotter.finish` hands them the time series (a ``.npy`` file next to
the outputs, named in a short message on a pipe, so the parent never blocks on a child
that is still drawing), writes nothing itself, and waits for both. On two cores the figures
then cost little more than the largest of them.

The figures are the same: the same functions of :mod:`harness.outputs.plots`, on the same
values (the array is saved and loaded bit for bit). A figure whose child failed is drawn
again in this process, so its error is reported as it would be without the children.
Without ``os.fork`` (Windows) the figures are drawn in this process, one after another.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from harness.config.scenario import Scenario
    from harness.sim.loop import RunResult

_DATA_NAME = ".timeseries-for-plots.npy"


def _figures(scenario: Scenario) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The figures of each child: (field then track, errors); field only for the AAPF-PID."""
    first = ("field", "track") if scenario.controller.type == "aapf_pid" else ("track",)
    return first, ("errors",)


def _ordered(names: tuple[str, ...]) -> list[str]:
    from harness.outputs.plots import FIGURE_ORDER

    return [n for n in FIGURE_ORDER if n in names]


def _draw(name: str, result: RunResult | None, scenario: Scenario, out_dir: Path) -> Path:
    from harness.outputs import plots

    if name == "field":
        return plots.field_figure(scenario.controller, scenario.leader.speed.final_mps, out_dir / "field.png")
    assert result is not None
    if name == "track":
        return plots.track_figure(result, out_dir / "track.png")
    return plots.errors_figure(result, out_dir / "errors.png")


def _read_message(fd: int) -> bytes:
    chunks: list[bytes] = []
    while True:
        b = os.read(fd, 4096)
        if not b:
            return b"".join(chunks)
        chunks.append(b)


def _child(fd: int, names: tuple[str, ...], scenario: Scenario, out_dir: Path) -> int:
    """Draw ``names`` (field first, it needs no data), then the rest once the data has come."""
    try:
        import pickle

        todo = list(names)
        if todo and todo[0] == "field":
            _draw(todo.pop(0), None, scenario, out_dir)
        message = _read_message(fd)
        if not message:  # the parent gave up (bad input, an error in the flight)
            return 0
        columns, data_path, divergence, trim, wall_s, versions = pickle.loads(message)
        if todo:
            import numpy as np

            from harness.sim.loop import RunResult

            result = RunResult(scenario=scenario, columns=columns, data=np.load(data_path), trim=trim,
                               divergence=divergence, wall_s=wall_s, versions=versions)
            for name in todo:
                _draw(name, result, scenario, out_dir)
        return 0
    except BaseException:  # noqa: BLE001  the parent draws it again and reports the error
        return 1


@dataclass
class Plotter:
    """The figures of one run being drawn in the background; :meth:`finish` waits for them."""

    scenario: Scenario
    out_dir: Path
    _pid: int | None = None  # the first child; it reaps the second and reports for both
    _fds: tuple[int, ...] = ()  # write ends of the pipes to the two children
    _names: tuple[tuple[str, ...], ...] = field(default_factory=tuple)

    def finish(self, result: RunResult) -> dict[str, Path]:
        """Hand the run to the children, wait for them; draw here what they did not."""
        first, second = _figures(self.scenario)
        names = first + second
        if self._pid is None:  # no children: draw here
            return {name: _draw(name, result, self.scenario, self.out_dir) for name in _ordered(names)}
        import pickle

        import numpy as np

        data_path = self.out_dir / _DATA_NAME
        failed: list[str] = []
        try:
            np.save(data_path, result.data, allow_pickle=False)
            message = pickle.dumps((result.columns, str(data_path), result.divergence, result.trim,
                                    result.wall_s, result.versions))
            for fd in self._fds:
                try:
                    os.write(fd, message)  # a few hundred bytes: fits the pipe, never blocks
                except OSError:
                    pass  # that child is gone: its figures are drawn again below
            self._close()
            _, status = os.waitpid(self._pid, 0)
            code = os.waitstatus_to_exitcode(status)
            for bit, group in ((1, first), (2, second)):
                if code < 0 or code & bit:
                    failed.extend(group)
        finally:
            self._pid = None
            data_path.unlink(missing_ok=True)
        for name in failed:  # again here: the error (if it recurs) is this process's, as without the children
            _draw(name, result, self.scenario, self.out_dir)
        return {name: self.out_dir / f"{name}.png" for name in _ordered(names)}

    def _close(self) -> None:
        for fd in self._fds:
            os.close(fd)
        self._fds = ()

    def cancel(self) -> None:
        """No run to draw: the children stop without drawing more."""
        if self._pid is not None:
            self._close()
            os.waitpid(self._pid, 0)
            self._pid = None


def start(scenario: Scenario, out_dir: Path) -> Plotter:
    """Start drawing the figures of a run of ``scenario`` into ``out_dir`` (see the module)."""
    plotter = Plotter(scenario, Path(out_dir))
    if not hasattr(os, "fork"):
        return plotter
    first, second = _figures(scenario)
    r1, w1 = os.pipe()
    r2, w2 = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:  # the child: import the plotting stack while the parent flies, then split in two
        code = 3
        try:
            os.close(w1)
            os.close(w2)
            import pandas  # noqa: F401  the figures read the DataFrame: imported before the data comes

            import harness.outputs.plots  # noqa: F401  matplotlib, once for both

            pid2 = os.fork()
            if pid2 == 0:
                os.close(r1)
                code = 3 if _child(r2, second, scenario, plotter.out_dir) else 0
            else:
                os.close(r2)
                code = 1 if _child(r1, first, scenario, plotter.out_dir) else 0
                _, status = os.waitpid(pid2, 0)
                code |= 0 if os.waitstatus_to_exitcode(status) == 0 else 2
        finally:
            os._exit(code)
    os.close(r1)
    os.close(r2)
    plotter._pid, plotter._fds = pid, (w1, w2)
    return plotter
