"""The set-up: venv check, make help, pyproject metadata, the constraints file.

No network, no pip, never touches the real .venv: fake environments in tmp_path.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "tools" / "venv_setup.py"


def _load():
    spec = importlib.util.spec_from_file_location("venv_setup", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


vs = _load()


def _fake_venv(tmp_path: Path, body: str, stamp: dict | None = None) -> Path:
    venv = tmp_path / "venv"
    (venv / "bin").mkdir(parents=True)
    py = venv / "bin" / "python"
    py.write_text("#!/bin/sh\n" + body + "\n")
    py.chmod(0o755)
    if stamp is not None:
        (venv / ".installed").write_text(json.dumps(stamp))
    return venv


def _check_cli(venv: Path, extras: str) -> tuple[int, str, str]:
    out = subprocess.run([sys.executable, str(SCRIPT), "check", str(venv), extras],
                         capture_output=True, text=True, timeout=30)
    return out.returncode, out.stdout.strip(), out.stderr.strip()


def test_wrong_version_venv_is_rebuilt(tmp_path):
    venv = _fake_venv(tmp_path, "echo 3.10.12", {"inputs": vs.inputs_hash(), "extras": ["test"]})
    rc, verdict, reason = _check_cli(venv, "test")
    assert (rc, verdict) == (1, "rebuild")
    assert "3.10.12" in reason


@pytest.mark.parametrize("body", ["exit 1", "echo garbage"])
def test_venv_whose_python_does_not_run_is_rebuilt(tmp_path, body):
    venv = _fake_venv(tmp_path, body, {"inputs": vs.inputs_hash(), "extras": ["test"]})
    assert _check_cli(venv, "")[:2] == (1, "rebuild")


def test_missing_venv_or_python_is_rebuilt(tmp_path):
    assert _check_cli(tmp_path / "nothing", "")[:2] == (1, "rebuild")
    (tmp_path / "empty").mkdir()
    assert _check_cli(tmp_path / "empty", "")[:2] == (1, "rebuild")


def test_unfinished_or_stale_install_is_rebuilt(tmp_path):
    venv = _fake_venv(tmp_path, "echo 3.11.7")  # venv made, install never finished
    assert _check_cli(venv, "")[:2] == (1, "rebuild")
    (venv / ".installed").write_text(json.dumps({"inputs": "0" * 64, "extras": ["test"]}))
    assert _check_cli(venv, "")[:2] == (1, "rebuild")
    (venv / ".installed").write_text("{not json")
    assert _check_cli(venv, "")[:2] == (1, "rebuild")


def test_extras_aware_stamp(tmp_path):
    venv = _fake_venv(tmp_path, "echo 3.11.7", {"inputs": vs.inputs_hash(), "extras": [],
                                                "compiled": vs.compiled_hash()})
    assert _check_cli(venv, "")[:2] == (0, "ok")            # make run: runtime deps suffice
    assert _check_cli(venv, "test")[:2] == (1, "install")   # make test: add the test extra
    (venv / ".installed").write_text(json.dumps({"inputs": vs.inputs_hash(), "extras": ["test"],
                                                 "compiled": vs.compiled_hash()}))
    assert _check_cli(venv, "test")[:2] == (0, "ok")
    assert _check_cli(venv, "")[:2] == (0, "ok")


def test_changed_compiled_parts_reinstall_the_project(tmp_path):
    stamp = {"inputs": vs.inputs_hash(), "extras": ["test"], "compiled": vs.compiled_hash()}
    venv = _fake_venv(tmp_path, "echo 3.11.7", stamp)
    assert _check_cli(venv, "test")[:2] == (0, "ok")
    for compiled in ("0" * 64, None):  # other C sources or setup.py; a venv stamped before they existed
        (venv / ".installed").write_text(json.dumps(stamp | {"compiled": compiled}))
        rc, verdict, reason = _check_cli(venv, "test")
        assert (rc, verdict) == (1, "install") and "C sources" in reason


def test_compiled_hash_follows_setup_py_and_every_c_source(tmp_path):
    (tmp_path / "harness" / "sim").mkdir(parents=True)
    (tmp_path / "setup.py").write_text("setup()")
    first = vs.compiled_hash(str(tmp_path))
    (tmp_path / "harness" / "sim" / "_x.c").write_text("int x;")
    second = vs.compiled_hash(str(tmp_path))
    (tmp_path / "harness" / "sim" / "_x.c").write_text("int y;")
    third = vs.compiled_hash(str(tmp_path))
    (tmp_path / "setup.py").write_text("setup(ext_modules=[])")
    assert len({first, second, third, vs.compiled_hash(str(tmp_path))}) == 4
    before = vs.compiled_hash(str(tmp_path))
    (tmp_path / "harness" / "notes.txt").write_text("not a source")
    assert vs.compiled_hash(str(tmp_path)) == before
    assert str(ROOT / "harness" / "sim" / "_loopkernel.c") in vs.compiled_sources()


def test_inputs_hash_follows_pyproject_and_constraints(tmp_path):
    a, b = tmp_path / "pyproject.toml", tmp_path / "constraints.txt"
    a.write_text("x")
    b.write_text("numpy==1")
    first = vs.inputs_hash((a, b))
    b.write_text("numpy==2")
    assert vs.inputs_hash((a, b)) != first


def test_too_old_python_is_one_clear_line(monkeypatch):
    monkeypatch.setattr(vs, "_runs", lambda exe: True)
    monkeypatch.setattr(vs.shutil, "which", lambda exe: "/x/" + exe if exe == "python3.12" else None)
    msg = vs.version_problem((3, 10, 12), "python3")
    assert msg == "python3 is Python 3.10.12, this project needs Python >= 3.11; try: make PYTHON=python3.12"
    monkeypatch.setattr(vs.shutil, "which", lambda exe: None)
    msg = vs.version_problem((3, 10, 12), "python3")
    assert msg.startswith("python3 is Python 3.10.12, this project needs Python >= 3.11; install")
    assert "\n" not in msg
    assert vs.version_problem((3, 11, 0), "python3") is None
    assert vs.version_problem((3, 13, 1), "python3") is None


def test_ensure_refuses_old_python_before_touching_anything(tmp_path):
    """The script itself, run by an old interpreter, stops with one line and leaves VENV alone."""
    candidates = [shutil.which("python3.10")] + sorted(
        str(p) for p in Path.home().glob(".pyenv/versions/3.10*/bin/python3.10"))
    old = next((c for c in candidates
                if c and subprocess.run([c, "-c", "pass"], capture_output=True).returncode == 0), None)
    if old is None:
        pytest.skip("no Python 3.10 here")
    venv = tmp_path / "venv"
    out = subprocess.run([old, str(SCRIPT), "ensure", str(venv), "test"], capture_output=True,
                         text=True, timeout=60,
                         env={**os.environ, "PYTHON_NAME": "python3", "PATH": "/usr/bin:/bin"})
    assert out.returncode == 1
    assert out.stderr.strip().startswith("make: python3 is Python 3.10")
    assert len(out.stderr.strip().splitlines()) == 1
    assert not venv.exists()


@pytest.mark.skipif(shutil.which("make") is None, reason="no make")
def test_make_help_lists_the_targets():
    out = subprocess.run(["make", "--no-print-directory", "-C", str(ROOT), "help"],
                         capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    listed = {m.group(1): m.group(2) for m in re.finditer(r"^\s*make (\S+)\s+(\S.*)$", out.stdout, re.M)}
    for target in ("run", "test", "lock", "help"):
        assert target in listed, out.stdout


@pytest.mark.skipif(shutil.which("make") is None, reason="no make")
@pytest.mark.parametrize("target,extras", [("run", "''"), ("test", "test")])
def test_run_and_test_go_through_the_check(target, extras):
    """make -n only prints: run asks for the runtime deps, test for the test extra."""
    out = subprocess.run(["make", "--no-print-directory", "-n", "-C", str(ROOT), target],
                         capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    assert f"tools/venv_setup.py ensure .venv {extras}" in out.stdout


def _pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_license_is_an_spdx_string_and_setuptools_can_read_it():
    data = _pyproject()
    assert data["project"]["license"] == "MIT"
    setuptools = [Requirement(r) for r in data["build-system"]["requires"]
                  if canonicalize_name(Requirement(r).name) == "setuptools"]
    assert setuptools and not setuptools[0].specifier.contains("76.99")  # SPDX strings: >= 77


def _pins() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "requirements" / "constraints.txt").read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            req = Requirement(line)
            specs = list(req.specifier)
            assert len(specs) == 1 and specs[0].operator == "==", line
            pins[canonicalize_name(req.name)] = specs[0].version
    return pins


def test_every_dependency_of_pyproject_is_pinned():
    data = _pyproject()["project"]
    reqs = list(data["dependencies"])
    for extra in data.get("optional-dependencies", {}).values():
        reqs += extra
    pins = _pins()
    assert canonicalize_name(data["name"]) not in pins  # the project itself is not pinned
    for line in reqs:
        req = Requirement(line)
        name = canonicalize_name(req.name)
        assert name in pins, f"{req.name} is in pyproject.toml but not in constraints.txt: run make lock"
        assert req.specifier.contains(pins[name], prereleases=True), (
            f"{req.name}=={pins[name]} in constraints.txt does not satisfy {line}: run make lock")


def test_the_project_bytecode_is_written_even_where_python_would_not(tmp_path, monkeypatch):
    """compile_bytecode writes each package's caches with the environment's Python although
    PYTHONDONTWRITEBYTECODE is set (where no command would write them), and a module that
    does not compile stops neither it nor the others."""
    for name in vs.PACKAGES:
        (tmp_path / name).mkdir()
        (tmp_path / name / "__init__.py").write_text("X = 1\n")
    (tmp_path / "harness" / "broken.py").write_text("def (:\n")
    monkeypatch.setattr(vs, "ROOT", str(tmp_path))
    monkeypatch.setenv("PYTHONDONTWRITEBYTECODE", "1")
    vs.compile_bytecode(str(Path(sys.executable).parent.parent))
    for name in vs.PACKAGES:
        assert list((tmp_path / name / "__pycache__").glob("__init__.*.pyc")), name
    assert not list((tmp_path / "harness" / "__pycache__").glob("broken.*.pyc"))
    vs.compile_bytecode(str(tmp_path / "no-venv"))  # no python there: nothing written, no error
