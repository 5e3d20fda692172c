"""Outputs the tools own: written whole under a temporary name, claimed before the work, and
replaced only when the tool itself wrote what is there.

- :func:`atomic_path` / :func:`write_text` / :func:`write_bytes` (from :mod:`harness.core.atomic`,
  which the aircraft declarations share): a file is written to a temporary sibling
  (``.<stem>.tmp-<pid><suffix>``) and renamed over its name, so a reader, a Ctrl-C or a full
  disk never leaves a truncated file under the real name.
- :func:`output_lock`: an exclusive ``flock`` on ``.<name>.lock`` beside an output, held for
  the whole command, so a second command into the same output is refused at the start instead
  of one result being lost at the end. The kernel drops the lock when its holder dies (even by
  ``kill -9``), so no lock is ever stale.
- :func:`claim_folder`: a run folder claimed (lock), checked (refused if it holds files, unless
  ``--force`` and every entry is one the tool writes), staged as ``.<name>.partial-<pid>`` and
  renamed into place; stale ``.partial-<pid>`` folders of dead processes are removed.
- :func:`refuse_to_replace`: the check every ``--force`` goes through: never a link, a device,
  a folder or a file the tool did not write.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import stat
from collections.abc import Callable, Iterator
from pathlib import Path

from harness.core.atomic import atomic_path, write_bytes, write_text  # noqa: F401  (re-exported: the one path)


class OutputRefused(ValueError):
    """An output that must not be written or replaced; ``str()`` is one line (bad input, exit 2)."""


def shown(path: Path | str) -> str:
    """A path for a one-line message (repr: quotes, and any undecodable byte escaped)."""
    return repr(str(path))


def kind(path: Path) -> str:
    """``missing``, ``link``, ``dir``, ``file`` (regular) or ``other`` (a device, fifo or
    socket), read without following a link."""
    try:
        st = os.lstat(path)
    except (FileNotFoundError, NotADirectoryError):  # (a file on the way: mkdir says so in one line)
        return "missing"
    if stat.S_ISLNK(st.st_mode):
        return "link"
    if stat.S_ISDIR(st.st_mode):
        return "dir"
    return "file" if stat.S_ISREG(st.st_mode) else "other"


def refuse_to_replace(path: Path, flag: str, ours: Callable[[Path], bool] | None = None,
                      prog: str = "the tool") -> None:
    """Raise :class:`OutputRefused` unless ``path`` is missing or a regular file that ``ours``
    accepts (None: any regular file)."""
    k = kind(path)
    if k == "missing":
        return
    if k == "link":
        raise OutputRefused(f"{flag}: {shown(path)} is a link; it is not replaced (give its target, or another name)")
    if k == "dir":
        raise OutputRefused(f"{flag}: {shown(path)} is a folder, not a file")
    if k == "other":
        raise OutputRefused(f"{flag}: {shown(path)} is not a regular file (a device?); it is not replaced")
    if ours is not None and not ours(path):
        raise OutputRefused(f"{flag}: {shown(path)} was not written by {prog}; it is not replaced "
                            "(move it away or choose another name)")


def savefig(fig, path: Path, **kwargs) -> Path:
    """``fig.savefig`` through :func:`atomic_path` (the format from ``path``'s suffix)."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip(".") or None, **kwargs)
    return path


def read_head(path: Path, n: int) -> bytes | None:
    """The first ``n`` bytes of ``path``, or None where it cannot be read (the marks below)."""
    try:
        with open(path, "rb") as f:
            return f.read(n)
    except OSError:
        return None


def is_matplotlib_png(path: Path) -> bool:
    """A regular PNG file that matplotlib wrote (its ``Software`` text chunk says so): the mark
    the tools' figures carry, so ``--force`` replaces a figure, never a user's picture."""
    head = read_head(path, 4096)
    return head is not None and head.startswith(b"\x89PNG\r\n\x1a\n") and b"Software\x00Matplotlib" in head


def starts_with(prefix: bytes) -> Callable[[Path], bool]:
    """The mark of a text output whose first bytes the tool always writes (a title, a header)."""
    def ours(path: Path) -> bool:
        return read_head(path, len(prefix)) == prefix
    return ours


def is_acmi(path: Path) -> bool:
    """A Tacview recording (text, or zipped): what ``aapf-export --force`` may replace."""
    head = read_head(path, 64)
    return head is not None and (head.lstrip(b"\xef\xbb\xbf").startswith(b"FileType=text/acmi/tacview")
                                 or head.startswith(b"PK\x03\x04"))


# --- locks -------------------------------------------------------------------------------------


def pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, ValueError):
        return True
    return True


@contextlib.contextmanager
def output_lock(target: Path, flag: str, prog: str) -> Iterator[None]:
    """Hold an exclusive lock on ``target`` (a file or folder that need not exist yet) for the
    block: ``.<name>.lock`` beside it, flocked, holding the holder's pid, removed on release.
    A second holder is refused in one line (:class:`OutputRefused`)."""
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock (the rename at the end is still atomic)
        yield
        return
    lock = target.parent / f".{target.name}.lock"
    while True:
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o644)
        except OSError as err:
            raise OutputRefused(f"{flag}: cannot lock {shown(target)} ({err.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
            os.close(fd)
            who = f" (pid {holder})" if holder.isdigit() else ""
            raise OutputRefused(f"{flag}: another {prog} is writing {shown(target)}{who}; "
                                "wait for it, or choose another name") from None
        try:
            same = os.fstat(fd).st_ino == os.lstat(lock).st_ino  # not unlinked by its last holder meanwhile
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        with contextlib.suppress(OSError):
            os.unlink(lock)  # while still held: the next holder sees a new file or none
        os.close(fd)


# --- run folders ---------------------------------------------------------------------------------

RUN_FILES = frozenset({"timeseries.csv", "timeseries.parquet", "summary.json", "errors.png", "track.png", "field.png",
                       "flight.acmi", "flight.zip.acmi"})
"""What ``aapf-run`` (and ``aapf-export``'s default) writes into a run folder (harness/outputs/files.py,
plots.py, harness/cli/replay.py)."""
FORMATION_FILES = frozenset({"summary.json", "leader.csv", "formation_top.png", "flight.acmi", "flight.zip.acmi"})
"""What it writes beside the ``follower_<i>/`` folders of a formation (harness/outputs/formation.py)."""
_FOLLOWER = re.compile(r"follower_\d+")


def foreign_entry(folder: Path) -> str | None:
    """The first entry of ``folder`` that ``aapf-run`` did not write (None: the folder is one
    of its runs). Its mark: a ``summary.json`` naming a scenario and its hash, beside only the
    regular files and ``follower_<i>`` folders a run writes."""
    summary = folder / "summary.json"
    if kind(summary) != "file":
        return "summary.json (missing)"
    try:
        data = json.loads(summary.read_bytes()[:10_000_000])
    except (OSError, ValueError):
        data = None
    if not isinstance(data, dict) or "scenario_hash" not in data:
        return "summary.json (not a run's)"
    for entry in sorted(os.listdir(folder)):
        k = kind(folder / entry)
        if k == "file" and entry in RUN_FILES | FORMATION_FILES:
            continue
        if k == "dir" and _FOLLOWER.fullmatch(entry):
            inner = [e for e in sorted(os.listdir(folder / entry)) if not (e in RUN_FILES and
                                                                           kind(folder / entry / e) == "file")]
            if not inner:
                continue
            return f"{entry}/{inner[0]}"
        return entry
    return None


def clean_stale(final: Path) -> None:
    """Remove ``.<name>.partial-<pid>`` / ``.<name>.old-<pid>`` folders whose process is gone
    (a run killed by ``kill -9``); called while holding ``final``'s lock."""
    pattern = re.compile(re.escape(f".{final.name}.") + r"(?:partial|old)-(\d+)")
    try:
        entries = os.listdir(final.parent)
    except OSError:
        return
    for entry in entries:
        m = pattern.fullmatch(entry)
        if m and int(m.group(1)) != os.getpid() and not pid_alive(int(m.group(1))) \
                and kind(final.parent / entry) == "dir":
            shutil.rmtree(final.parent / entry, ignore_errors=True)


def check_run_folder(path: Path, force: bool, flag: str = "--out", prog: str = "aapf-run") -> None:
    """Refuse an output folder that would mix two runs' files or lose someone else's: a link
    or a file in its place always; a folder holding files unless ``force``, and with ``force``
    unless every entry is one ``prog`` writes (:func:`foreign_entry`)."""
    k = kind(path)
    if k == "link":
        raise OutputRefused(f"{flag}: {shown(path)} is a link; a run folder is never written through one")
    if k in ("file", "other"):
        raise OutputRefused(f"{flag}: is a file, not a folder, got {shown(path)}")
    if k != "dir" or not os.listdir(path):
        return
    if not force:
        raise OutputRefused(f"{flag}: {shown(path)} holds files already; use --force to replace it "
                            "or --out for another folder")
    foreign = foreign_entry(path)
    if foreign is not None:
        raise OutputRefused(f"{flag}: --force replaces only a folder {prog} wrote, and {shown(path)} holds "
                            f"{foreign!r}; move it away or use --out for another folder")


class Claim:
    """A claimed run folder: write into ``tmp``, then :meth:`commit` renames it to ``final``."""

    def __init__(self, final: Path, tmp: Path):
        self.final, self.tmp, self.committed = final, tmp, False

    def commit(self) -> Path:
        """Put the staged run in place: an old ``final`` (checked at the claim) moved aside
        first and removed after, so ``final`` is at every moment one whole run or none."""
        old = self.final.parent / f".{self.final.name}.old-{os.getpid()}"
        if kind(self.final) == "dir":
            os.rename(self.final, old)
        os.rename(self.tmp, self.final)
        self.committed = True
        shutil.rmtree(old, ignore_errors=True)
        return self.final


@contextlib.contextmanager
def claim_folder(final: Path, force: bool, flag: str = "--out", prog: str = "aapf-run") -> Iterator[Claim]:
    """Claim ``final`` for a run: yield a :class:`Claim` whose staging folder to write into.

    At the start, under :func:`output_lock` (held to the end): stale partial folders are
    removed and ``final`` is checked (:func:`check_run_folder`), so a second run into it is
    refused before it flies. :meth:`Claim.commit` renames the staging folder into place; a
    claim left without commit (bad input, an error, Ctrl-C) removes it. So ``final`` holds one
    whole run, or none."""
    final = Path(final)
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise OutputRefused(f"{flag}: cannot create {shown(final)} ({err.strerror})") from None
    with output_lock(final, flag, prog):
        clean_stale(final)
        check_run_folder(final, force, flag, prog)
        tmp = final.parent / f".{final.name}.partial-{os.getpid()}"
        shutil.rmtree(tmp, ignore_errors=True)
        try:
            tmp.mkdir()
        except OSError as err:
            raise OutputRefused(f"{flag}: cannot create {shown(final)} ({err.strerror})") from None
        claim = Claim(final, tmp)
        try:
            yield claim
        finally:
            if not claim.committed:
                shutil.rmtree(tmp, ignore_errors=True)
