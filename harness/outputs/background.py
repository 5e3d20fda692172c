"""``aapf-run``'s figures drawn off the critical path, in a forked process (POSIX).

The three PNGs cost more than the flight of a 100 s scenario: importing matplotlib and
loading its font and mathtext parser, then each figure's rendering (docs/performance.md).
None of it needs to wait for anything but its data, so :func:`start` forks, once the command
line is parsed and the harness imported, one process that imports :mod:`harness.outputs.plots` while the
parent reads the scenario and flies. :meth:`Plotter.begin` hands it the scenario and the
output folder: it draws ``field.png`` at once (it needs the scenario only), then waits for
the run's data. After the flight :meth:`Plotter.finish` hands it the time series, writes
nothing itself, and waits while ``track.png`` and ``errors.png`` are drawn one after the other.
Everything handed over goes through a file in the output folder named in a short message on
a pipe, so the parent never blocks on a child that is still importing or drawing.

One process draws all three: a process per data figure drew the two side by side on two
cores, for about 0.1 s of wall time, but cost more CPU than it saved in waiting (each
process's copy-on-write page faults and its matplotlib caches filled anew: 11 k more page
faults, a tenth more CPU for the whole command, measured by ``benchmarks/bench_command.py
--against``).

The figures are the same: the same functions of :mod:`harness.outputs.plots`, on the same
values (the array is saved and loaded bit for bit). A figure that failed in the child is drawn
again in this process, so its error is reported as it would be without the child.
Without ``os.fork`` (Windows) the figures are drawn in this process, one after another.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from harness.config.scenario import Scenario
    from harness.sim.loop import RunResult

_DATA_NAME = ".timeseries-for-plots.npy"
_SCENARIO_NAME = ".scenario-for-plots.pickle"


def _groups(scenario: Scenario) -> tuple[tuple[str, ...], ...]:
    """The figures in the order the plotting process draws them, each group reported on its
    own: the field (AAPF-PID only: it needs no data, so it is drawn during the flight), then
    each figure of the run's data."""
    return (("field",) if scenario.controller.type == "aapf_pid" else (), ("track",), ("errors",))


_N_GROUPS = 3


def _ordered(names: tuple[str, ...]) -> list[str]:
    from harness.outputs.figures import FIGURE_ORDER  # not from plots: that imports matplotlib

    return [n for n in FIGURE_ORDER if n in names]


def _draw(name: str, result: RunResult | None, scenario: Scenario, out_dir: Path) -> Path:
    from harness.outputs import plots

    if name == "field":
        return plots.field_figure(scenario.controller, scenario.leader.speed.final_mps, out_dir / "field.png")
    assert result is not None
    if name == "track":
        return plots.track_figure(result, out_dir / "track.png")
    return plots.errors_figure(result, out_dir / "errors.png")


class _Deferred(ModuleType):
    """A module that stands in for another during the plotting process's import: the real
    module is imported when one of its attributes is first read."""

    def __getattr__(self, attr: str):
        if attr.startswith("__"):  # the import machinery's probes (``__path__``): not a package
            raise AttributeError(attr)
        if sys.modules.get(self.__name__) is self:
            del sys.modules[self.__name__]
        import importlib

        return getattr(importlib.import_module(self.__name__), attr)


def _deferred_callable(module: str, name: str):
    """A stand-in for ``module.name`` that a module binds at import and may call later: the
    real module is imported on the first call."""

    def call(*args, **kwargs):
        import importlib

        return getattr(importlib.import_module(module), name)(*args, **kwargs)

    return call


def _import_plots() -> ModuleType:
    """:mod:`harness.outputs.plots` imported for drawing only, without what a process that
    only saves PNGs never reads (the figures are the same bytes: a test):

    - the ``set()`` of every artist class matplotlib defines: its signature and docstring,
      built from every property's setter and its docstring (``ArtistInspector``,
      ``kwdoc``): about half of the import's instructions, the docstrings alone 40 %.
      ``set()`` itself works as before;
    - the docstrings' ``%(name)s`` substitutions (``matplotlib._docstring``: each decorated
      function's and class's docstring cleaned and formatted at import); the docstrings
      stay as written;
    - the 3-D axes (``mpl_toolkits.mplot3d``), which ``matplotlib.projections`` registers
      when it can import them;
    - fontTools' glyph-name tables, which ``matplotlib.dviread`` imports for TeX fonts: a
      stand-in imports them if they are ever read;
    - Pillow, which ``matplotlib.image``, ``colors`` and ``backend_agg`` import for images,
      notebooks' colormap previews and JPEG or AVIF output (the PNGs are written without
      it, :mod:`harness.outputs.png`): stand-ins import it if it is ever read;

    and every axis's ticks after its first are copies of the first (:mod:`harness.outputs.mpl_ticks`),
    the text drawn without repeating its font's metrics and sizes (:mod:`harness.outputs.mpl_text`),
    the fonts matched with their pure scores remembered (:mod:`harness.outputs.mpl_fonts`).

    The stand-ins leave ``sys.modules`` once the import is done, so a later import is real."""
    no_3d = ModuleType("mpl_toolkits.mplot3d")
    no_3d.Axes3D = None  # type: ignore[attr-defined]  # matplotlib.projections: "the 3D projection is not available"
    font_tools, agl = _Deferred("fontTools"), _Deferred("fontTools.agl")
    font_tools.agl = agl  # type: ignore[attr-defined]
    pil, pil_image, pil_png, pil_features = (_Deferred(f"PIL{n}")
                                             for n in ("", ".Image", ".PngImagePlugin", ".features"))
    pil.Image, pil.PngImagePlugin, pil.features = pil_image, pil_png, pil_features  # type: ignore[attr-defined]
    pil_png.PngInfo = _deferred_callable("PIL.PngImagePlugin", "PngInfo")  # type: ignore[attr-defined]  # colors reads it
    stand_ins = {"mpl_toolkits.mplot3d": no_3d, "fontTools": font_tools, "fontTools.agl": agl, "PIL": pil,
                 "PIL.Image": pil_image, "PIL.PngImagePlugin": pil_png, "PIL.features": pil_features}
    stand_ins = {name: module for name, module in stand_ins.items() if name not in sys.modules}
    sys.modules.update(stand_ins)  # before matplotlib's first module: its colors import Pillow
    try:
        import matplotlib._docstring

        matplotlib._docstring.Substitution.__call__ = lambda self, func: func  # type: ignore[method-assign]
        matplotlib._docstring._ArtistPropertiesSubstitution.__call__ = lambda self, obj: obj  # type: ignore[method-assign]
        import matplotlib.artist

        matplotlib.artist.kwdoc = lambda artist: ""  # its only use is docstring text
        matplotlib.artist.Artist._update_set_signature_and_docstring = classmethod(lambda cls: None)  # type: ignore[attr-defined]
        from harness.outputs import plots
    finally:
        for name, module in stand_ins.items():
            if sys.modules.get(name) is module:
                del sys.modules[name]
    from harness.outputs import mpl_fonts, mpl_text, mpl_ticks

    mpl_ticks.install()
    mpl_text.install()
    mpl_fonts.install()
    return plots


def _read_message(fd: int) -> bytes:
    """The rest of what the parent writes on ``fd``: empty if it gave up."""
    chunks: list[bytes] = []
    while True:
        b = os.read(fd, 4096)
        if not b:
            return b"".join(chunks)
        chunks.append(b)


def _load_result(message: bytes, scenario: Scenario) -> RunResult:
    """The run :meth:`Plotter.finish` handed over."""
    import pickle

    import numpy as np

    from harness.sim.loop import RunResult

    columns, data_path, divergence, trim, wall_s, versions = pickle.loads(message)
    return RunResult(scenario=scenario, columns=columns, data=np.load(data_path), trim=trim,
                     divergence=divergence, wall_s=wall_s, versions=versions)


def _drawn(names: tuple[str, ...], result: RunResult | None, scenario: Scenario, out_dir: Path) -> bool:
    """Draw ``names``; False if one failed (the parent draws the group again and reports it)."""
    try:
        for name in names:
            _draw(name, result, scenario, out_dir)
        return True
    except BaseException:  # noqa: BLE001
        return False


def _plotting_process(fds: tuple[int, int]) -> int:
    """The forked process: import, wait for the scenario, draw the field, wait for the run's
    data, draw its figures (exit code: bit ``i`` set when group ``i`` of :func:`_groups`
    failed; 0 also when the parent gave up)."""
    import pickle

    plots = _import_plots()
    plots.warm_up()  # matplotlib imported, fonts and the mathtext parser loaded
    where = _read_message(fds[0])  # the scenario's hand-over file (the parent closes the pipe after it)
    if not where:  # the parent gave up before the flight (bad input, a formation, Ctrl-C)
        return 0
    scenario, out_dir = pickle.loads(Path(os.fsdecode(where)).read_bytes())  # a path of any bytes
    groups = _groups(scenario)
    code = 0 if _drawn(groups[0], None, scenario, out_dir) else 1
    message = _read_message(fds[1])
    if not message:  # the parent gave up (an error in the flight)
        return 0
    try:
        result = _load_result(message, scenario)
    except BaseException:  # noqa: BLE001  the parent draws them itself
        return code | sum(1 << i for i in range(1, len(groups)))
    for i in range(1, len(groups)):
        if not _drawn(groups[i], result, scenario, out_dir):
            code |= 1 << i
    return code


@dataclass
class Plotter:
    """The figures of one run being drawn in the background: :meth:`begin` once the scenario
    and the folder are known, :meth:`finish` after the flight (or :meth:`cancel`)."""

    scenario: Scenario | None = None
    out_dir: Path | None = None
    _pid: int | None = None  # the forked process that draws them all
    _fds: tuple[int, ...] = ()  # write ends of the pipes: the scenario's, the run's

    def begin(self, scenario: Scenario, out_dir: Path) -> None:
        """Hand the scenario and the output folder over: the field is drawn from now on."""
        self.scenario, self.out_dir = scenario, Path(out_dir)
        if self._pid is None:
            return
        import pickle

        where = self.out_dir / _SCENARIO_NAME
        where.write_bytes(pickle.dumps((scenario, self.out_dir)))
        self._send(self._fds[:1], os.fsencode(where))
        os.close(self._fds[0])  # end of the message
        self._fds = (-1, *self._fds[1:])

    def finish(self, result: RunResult) -> dict[str, Path]:
        """Hand the run to the plotting process, wait for it; draw here what it did not."""
        assert self.scenario is not None and self.out_dir is not None, "begin() first"
        groups = _groups(self.scenario)
        names = tuple(name for group in groups for name in group)
        if self._pid is None:  # no plotting process: draw here
            return {name: _draw(name, result, self.scenario, self.out_dir) for name in _ordered(names)}
        import pickle

        import numpy as np

        data_path = self.out_dir / _DATA_NAME
        failed: list[str] = []
        try:
            np.save(data_path, result.data, allow_pickle=False)
            self._send(self._fds[1:], pickle.dumps((result.columns, str(data_path), result.divergence, result.trim,
                                                    result.wall_s, result.versions)))
            code = self._wait()
            for i, group in enumerate(groups):
                if code < 0 or code & (1 << i):
                    failed.extend(group)
        finally:
            data_path.unlink(missing_ok=True)
            (self.out_dir / _SCENARIO_NAME).unlink(missing_ok=True)
        for name in failed:  # again here: the error (if it recurs) is this process's, as without the fork
            _draw(name, result, self.scenario, self.out_dir)
        return {name: self.out_dir / f"{name}.png" for name in _ordered(names)}

    @staticmethod
    def _send(fds: tuple[int, ...], message: bytes) -> None:
        for fd in fds:
            try:
                os.write(fd, message)  # a few hundred bytes: fits the pipe, never blocks
            except OSError:
                pass  # the plotting process is gone: its figures are drawn again by finish()

    def _wait(self) -> int:
        for fd in self._fds:
            if fd >= 0:
                os.close(fd)
        self._fds = ()
        assert self._pid is not None
        _, status = os.waitpid(self._pid, 0)
        self._pid = None
        return os.waitstatus_to_exitcode(status)

    def cancel(self) -> None:
        """No run to draw (or no more): the plotting process stops without drawing more. Idempotent.

        Before :meth:`begin` the process is only importing: it is killed, so that a one-line
        error after bad input is not held up by matplotlib's import."""
        if self._pid is not None:
            if self.scenario is None:
                import signal

                os.kill(self._pid, signal.SIGKILL)
            self._wait()
        if self.out_dir is not None:
            (self.out_dir / _SCENARIO_NAME).unlink(missing_ok=True)


def start() -> Plotter:
    """Fork the plotting process now (see the module); :meth:`Plotter.begin` gives it its run."""
    plotter = Plotter()
    if not hasattr(os, "fork"):
        return plotter
    pipes = [os.pipe(), os.pipe()]  # the scenario's, the run's
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:
        code = (1 << _N_GROUPS) - 1
        try:
            for _, w in pipes:
                os.close(w)
            code = _plotting_process((pipes[0][0], pipes[1][0]))
        except BaseException:  # noqa: BLE001  (an import failed, Ctrl-C): the parent draws them itself
            code = (1 << _N_GROUPS) - 1
        finally:
            os._exit(code)
    for r, _ in pipes:
        os.close(r)
    plotter._pid, plotter._fds = pid, tuple(w for _, w in pipes)
    return plotter
