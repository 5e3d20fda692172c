"""Set up, check and lock the project's virtual environment (used by the Makefile).

    python tools/venv_setup.py ensure VENV [EXTRAS]   make VENV fit for EXTRAS (rebuild if not)
    python tools/venv_setup.py check VENV [EXTRAS]    print ok | install | rebuild (reason on stderr)
    python tools/venv_setup.py lock OUT               write a fresh pip freeze of every extra to OUT

EXTRAS is a comma-separated list of pyproject extras ("" for the runtime dependencies only).
An environment is fit when VENV/bin/python runs and is Python >= 3.11, and VENV/.installed
records a finished install of the same pyproject.toml and constraints file with at least
those extras, and of the same compiled parts (setup.py and the C sources under harness/).
Anything else (a .venv left by a failed install, made by another Python, or from older
inputs) is removed and made again; changed compiled parts only reinstall the project, which
builds them again (or, if they do not build, goes on without them: they are optional).

This file must parse on old Pythons too: it is what tells the user their python3 is too old.
"""

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

MIN_PYTHON = (3, 11)
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PYPROJECT = os.path.join(ROOT, "pyproject.toml")
CONSTRAINTS = os.path.join(ROOT, "requirements", "constraints.txt")
SETUP_PY = os.path.join(ROOT, "setup.py")
PROJECT = "aapf-pid-harness"
STAMP = ".installed"


def say(msg):
    print(msg, flush=True)


def version_problem(version, name):
    """One line if ``version`` (a tuple) is below MIN_PYTHON, else None."""
    if tuple(version[:2]) >= MIN_PYTHON:
        return None
    have = ".".join(str(v) for v in version[:3])
    need = "%d.%d" % MIN_PYTHON
    hint = ""
    for minor in range(16, MIN_PYTHON[1] - 1, -1):
        cand = "python3.%d" % minor
        if shutil.which(cand) and _runs(cand):
            hint = "; try: make PYTHON=%s" % cand
            break
    if not hint:
        hint = "; install Python >= %s and run: make PYTHON=/path/to/python3.%d" % (need, MIN_PYTHON[1])
    return "%s is Python %s, this project needs Python >= %s%s" % (name, have, need, hint)


def _runs(exe):
    try:
        return subprocess.run([exe, "-c", "pass"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, timeout=20).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def _digest(paths, label):
    """sha256 of each path's ``label(path)`` and contents ("<missing>" for a file not there)."""
    h = hashlib.sha256()
    for path in paths:
        h.update(label(path).encode() + b"\0")
        try:
            with open(path, "rb") as f:
                h.update(f.read())
        except OSError:
            h.update(b"<missing>")
        h.update(b"\0")
    return h.hexdigest()


def inputs_hash(paths=(PYPROJECT, CONSTRAINTS)):
    """What the install was made from: pyproject.toml and the constraints file."""
    return _digest(paths, os.path.basename)


def compiled_sources(root=ROOT):
    """setup.py and the C sources of the optional extensions, sorted."""
    found = [os.path.join(root, "setup.py")]
    for folder, dirs, files in os.walk(os.path.join(root, "harness")):
        dirs.sort()
        found.extend(os.path.join(folder, f) for f in sorted(files) if f.endswith((".c", ".h")))
    return found


def compiled_hash(root=ROOT):
    """What the install's compiled parts were built from (paths relative to ``root``)."""
    return _digest(compiled_sources(root), lambda path: os.path.relpath(path, root))


def parse_extras(text):
    return sorted(e.strip() for e in (text or "").split(",") if e.strip())


def venv_python_version(venv):
    """(major, minor, micro) of VENV/bin/python, or a string saying why there is none."""
    exe = os.path.join(venv, "bin", "python")
    if not os.path.exists(exe):
        return "%s does not exist" % exe
    try:
        out = subprocess.run([exe, "-c", "import sys; print('%d.%d.%d' % sys.version_info[:3])"],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             timeout=30, text=True)
    except (OSError, subprocess.SubprocessError) as exc:
        return "%s does not run (%s)" % (exe, exc.__class__.__name__)
    m = re.match(r"^\s*(\d+)\.(\d+)(?:\.(\d+))?", out.stdout or "")
    if out.returncode != 0 or not m:
        return "%s does not run (exit %d)" % (exe, out.returncode)
    return tuple(int(g or 0) for g in m.groups())


def read_stamp(venv):
    try:
        with open(os.path.join(venv, STAMP)) as f:
            stamp = json.load(f)
        return stamp if isinstance(stamp, dict) else None
    except (OSError, ValueError):
        return None


def check(venv, extras, digest=None, compiled=None):
    """('ok' | 'install' | 'rebuild', reason) for a VENV that should hold EXTRAS."""
    digest = digest or inputs_hash()
    compiled = compiled or compiled_hash()
    if not os.path.isdir(venv):
        return "rebuild", "no %s yet" % venv
    version = venv_python_version(venv)
    if isinstance(version, str):
        return "rebuild", version
    if tuple(version[:2]) < MIN_PYTHON:
        return "rebuild", "%s is Python %s, not >= %d.%d" % (
            venv, ".".join(map(str, version)), MIN_PYTHON[0], MIN_PYTHON[1])
    stamp = read_stamp(venv)
    if stamp is None:
        return "rebuild", "%s holds no finished install" % venv
    if stamp.get("inputs") != digest:
        return "rebuild", "pyproject.toml or requirements/constraints.txt changed since %s was made" % venv
    missing = sorted(set(extras) - set(stamp.get("extras") or []))
    if missing:
        return "install", "%s lacks the extras %s" % (venv, ",".join(missing))
    if stamp.get("compiled") != compiled:
        return "install", "setup.py or the C sources changed since %s was built" % venv
    return "ok", "%s is ready" % venv


def _spec(extras):
    return "." + ("[%s]" % ",".join(extras) if extras else "")


def _pip(venv, *args):
    cmd = [os.path.join(venv, "bin", "python"), "-m", "pip", "--quiet"] + list(args)
    return subprocess.run(cmd, cwd=ROOT).returncode == 0


def _install(venv, extras, digest):
    """Install the project with EXTRAS into VENV from the constraints file; stamp on success."""
    stamp_path = os.path.join(venv, STAMP)
    old = read_stamp(venv) or {}
    if os.path.exists(stamp_path):
        os.remove(stamp_path)  # a half-done install must not look finished
    want = sorted(set(extras) | set(old.get("extras") or []))
    if not _pip(venv, "install", "-c", CONSTRAINTS, "-e", _spec(want)):
        return False
    with open(stamp_path, "w") as f:
        json.dump({"inputs": digest, "extras": want, "compiled": compiled_hash(),
                   "python": "%d.%d.%d" % sys.version_info[:3]}, f)
        f.write("\n")
    return True


def _rebuild(venv, extras, digest):
    if os.path.lexists(venv):
        shutil.rmtree(venv) if os.path.isdir(venv) and not os.path.islink(venv) else os.remove(venv)
    if subprocess.run([sys.executable, "-m", "venv", venv]).returncode != 0:
        return False
    return _pip(venv, "install", "--upgrade", "pip") and _install(venv, extras, digest)


PACKAGES = ("aapf_pid", "baselines", "harness")


def compile_bytecode(venv):
    """Write the project's bytecode caches (``__pycache__``, which git ignores), as pip does for
    an installed package: an editable install has none, and where ``PYTHONDONTWRITEBYTECODE``
    is set (common in containers) no command would ever write them, so every command and every
    worker it spawns would compile each module it imports (0.1 to 0.15 s of CPU for
    ``aapf-run``). Up-to-date caches are left as they are (about 0.06 s for all). A module
    that does not compile is left to the command that imports it to report."""
    exe = os.path.join(venv, "bin", "python")
    try:
        subprocess.run([exe, "-m", "compileall", "-q"] + [os.path.join(ROOT, p) for p in PACKAGES],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=300)
    except (OSError, subprocess.SubprocessError):
        pass  # only a speed-up: the commands compile what they import without it


def _what(extras):
    return "runtime dependencies" + (" + extras " + ",".join(extras) if extras else "")


def ensure(venv, extras):
    """Make VENV fit for EXTRAS (module docstring), then write the project's bytecode caches."""
    code = _ensure(venv, extras)
    if code == 0:
        compile_bytecode(venv)
    return code


def _ensure(venv, extras):
    problem = version_problem(sys.version_info, os.environ.get("PYTHON_NAME") or sys.executable)
    if problem:
        print("make: " + problem, file=sys.stderr)
        return 1
    if not os.path.exists(CONSTRAINTS):
        print("make: %s is missing; run: make lock" % os.path.relpath(CONSTRAINTS, ROOT), file=sys.stderr)
        return 1
    digest = inputs_hash()
    verdict, reason = check(venv, extras, digest)
    if verdict == "ok":
        return 0
    if verdict == "install":
        say("adding to %s: %s (%s; about a minute)..." % (venv, _what(extras), reason))
        if _install(venv, extras, digest):
            say("done: %s ready" % venv)
            return 0
        reason = "adding to it failed"
    say("setting up %s with Python %d.%d.%d, %s (%s; first time: 2-3 min)..."
        % (venv, sys.version_info[0], sys.version_info[1], sys.version_info[2], _what(extras), reason))
    if not _rebuild(venv, extras, digest):
        print("make: setting up %s failed (see pip's message above); the next make starts it afresh" % venv,
              file=sys.stderr)
        return 1
    say("done: %s ready" % venv)
    return 0


def lock(out):
    """A fresh venv from pyproject.toml alone (every extra, no constraints); its freeze to OUT."""
    problem = version_problem(sys.version_info, os.environ.get("PYTHON_NAME") or sys.executable)
    if problem:
        print("make: " + problem, file=sys.stderr)
        return 1
    import tomllib

    with open(PYPROJECT, "rb") as f:
        extras = sorted(tomllib.load(f)["project"].get("optional-dependencies", {}))
    tmp = tempfile.mkdtemp(prefix="aapf-lock-")
    try:
        venv = os.path.join(tmp, "venv")
        say("locking: fresh venv in %s with %s (a few minutes)..." % (tmp, _spec(extras)))
        if subprocess.run([sys.executable, "-m", "venv", venv]).returncode != 0:
            return 1
        if not (_pip(venv, "install", "--upgrade", "pip")
                and _pip(venv, "install", "--no-cache-dir", _spec(extras))):
            print("make lock: installing %s failed" % _spec(extras), file=sys.stderr)
            return 1
        freeze = subprocess.run([os.path.join(venv, "bin", "python"), "-m", "pip", "freeze",
                                 "--exclude", PROJECT], stdout=subprocess.PIPE, check=True,
                                text=True).stdout
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    pins = sorted((line.strip() for line in freeze.splitlines()
                   if line.strip() and not line.startswith(("#", "-e"))),
                  key=lambda s: s.lower())
    header = ["# Pins for reproducible installs: `make run` / `make test` install with -c this file.",
              "# Written by `make lock` (pip freeze of a fresh venv with %s from pyproject.toml"
              % _spec(extras),
              "# alone, Python %d.%d, %s). Do not edit: change pyproject.toml, then run make lock."
              % (sys.version_info[0], sys.version_info[1], sys.platform)]
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tmp_out = out + ".tmp"
    with open(tmp_out, "w") as f:
        f.write("\n".join(header + pins) + "\n")
    os.replace(tmp_out, out)
    say("done: %s pins %d packages" % (os.path.relpath(out, ROOT), len(pins)))
    return 0


def main(argv):
    if len(argv) >= 2 and argv[0] == "ensure":
        return ensure(argv[1], parse_extras(argv[2] if len(argv) > 2 else ""))
    if len(argv) >= 2 and argv[0] == "check":
        verdict, reason = check(argv[1], parse_extras(argv[2] if len(argv) > 2 else ""))
        print(verdict)
        print(reason, file=sys.stderr)
        return 0 if verdict == "ok" else 1
    if len(argv) == 2 and argv[0] == "lock":
        return lock(argv[1])
    print("\n".join(__doc__.splitlines()[2:5]), file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
