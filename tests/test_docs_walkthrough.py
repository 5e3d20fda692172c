"""The new-controller walk-through of docs/architecture.md is a file a contributor pastes as it
is printed: it must pass the project's mypy (``make test`` runs it first) and register.

The block is read from the doc each time, so an edit of the doc or of the API it uses that
breaks the printed file fails here, not in a contributor's hands.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "architecture.md"
HEADING = "### Walk-through: a new controller in one file"


def _walkthrough() -> tuple[str, str]:
    """The module name the walk-through gives (``harness/controllers/<name>.py``) and its code."""
    text = DOC.read_text(encoding="utf-8")
    assert HEADING in text, f"{DOC.name} lost its heading {HEADING!r}"
    section = text[text.index(HEADING):]
    name = re.search(r"`harness/controllers/(\w+)\.py`", section)
    code = re.search(r"```python\n(.*?)```", section, re.S)
    assert name and code, f"no module name or no python block after {HEADING!r}"
    return name.group(1), code.group(1)


def _module(tmp_path: Path) -> Path:
    name, code = _walkthrough()
    path = tmp_path / f"{name}.py"
    path.write_text(code, encoding="utf-8")
    return path


def test_the_walkthrough_type_checks_as_printed(tmp_path):
    path = _module(tmp_path)
    env = dict(os.environ, MYPYPATH=str(ROOT))
    done = subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(ROOT / "pyproject.toml"),
                           "--cache-dir", str(tmp_path / "mypy_cache"), "--no-error-summary", str(path)],
                          capture_output=True, text=True, cwd=ROOT, env=env)
    assert done.returncode == 0, done.stdout + done.stderr


def test_the_walkthrough_registers_and_builds(tmp_path):
    path = _module(tmp_path)
    probe = (f"import sys; sys.path.insert(0, {str(tmp_path)!r})\n"
             f"import {path.stem}\n"
             "from harness.controllers import build_controller, controller_spec, controller_types\n"
             f"spec = controller_spec({path.stem!r})\n"
             "loop = build_controller(spec.config.model_validate({'type': spec.type}))\n"
             f"assert {path.stem!r} in controller_types() and loop.term_names == ('term_heading_rad',)\n")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
