"""No tracked text file cites a path that exists only on one machine.

The repository must read the same on every clone: a citation of a workspace folder outside
it (the home or work directory of the machine it was written on, a scratch file under the
system temporary folder, a sibling folder reached with ``..``) is a dead link everywhere
else. Documents the project relies on live in the repository (``docs/equations.md``) and
are cited by their path from the repository root.

What counts as such a path (the patterns are assembled below so that this file does not
match itself):

- an absolute path starting at the machine's work or root-home folder, anywhere;
- an absolute path under the temporary folder where it is cited: anywhere in a document or
  a configuration file, and in the comments and docstrings of Python files (a Python string
  used at run time is code, not a citation);
- a relative path climbing out of the repository into a ``shared`` folder, or a citation of
  that folder's ``docs/`` or ``paper/`` as if it were part of the repository.

"Absolute" means the leading slash does not continue a longer name: a folder of that name
inside a relative path or a URL is not flagged (the examples below build both).
"""

from __future__ import annotations

import ast
import io
import re
import subprocess
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SUFFIXES = {".py", ".md", ".yaml", ".yml", ".toml", ".xml", ".txt"}
NAMES = {"Makefile"}

_S = "/"
# not preceded by a character that would make the slash the middle of a longer name
_ABS = r"(?<![\w.\-~$])"
ALWAYS = re.compile(
    _ABS + _S + r"(?:work|root)" + _S  # the machine's work folder, root's home
    + r"|\.\." + _S + r"shared\b"  # climbing out of the repository into shared
    + r"|(?<![\w.\-/])shared" + _S + r"(?:docs|paper)" + _S  # the workspace's shared folder
)
CITED_TMP = re.compile(_ABS + _S + "tmp" + _S + r"\w")


def _tracked_text_files() -> list[Path]:
    try:
        out = subprocess.run(
            ["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True, text=True
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    paths = [ROOT / p for p in out.split("\0") if p]
    return [p for p in paths if (p.suffix in SUFFIXES or p.name in NAMES) and p.is_file()]


def _python_citations(text: str) -> list[tuple[int, str]]:
    """(line, text) of every comment and docstring of a Python source."""
    found: list[tuple[int, str]] = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.COMMENT:
                found.append((tok.start[0], tok.string))
        tree = ast.parse(text)
    except (SyntaxError, tokenize.TokenError):
        return [(1, text)]  # unparsable: treat all of it as prose
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                if isinstance(body[0].value.value, str):
                    found.append((body[0].lineno, body[0].value.value))
    return found


def machine_paths(name: str, text: str) -> list[tuple[int, str]]:
    """``(line, matched text)`` of every machine-specific path in a file named ``name``."""
    hits = []
    for m in ALWAYS.finditer(text):
        hits.append((text.count("\n", 0, m.start()) + 1, m.group()))
    if name.endswith(".py"):
        for line, prose in _python_citations(text):
            for m in CITED_TMP.finditer(prose):
                hits.append((line + prose.count("\n", 0, m.start()), m.group()))
    else:
        for m in CITED_TMP.finditer(text):
            hits.append((text.count("\n", 0, m.start()) + 1, m.group()))
    return sorted(hits)


def test_no_tracked_file_cites_a_machine_path():
    bad = []
    for path in _tracked_text_files():
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        rel = path.relative_to(ROOT).as_posix()
        bad += [f"{rel}:{line}: {hit!r}" for line, hit in machine_paths(rel, text)]
    assert not bad, "paths that exist only on one machine (cite docs/equations.md etc. instead):\n" + "\n".join(bad)


W, R, T = _S + "work" + _S, _S + "root" + _S, _S + "tmp" + _S


@pytest.mark.parametrize(
    ("name", "text"),
    [
        ("a.md", f"see `{W}shared{_S}docs/equations.md`"),
        ("a.md", f"(source: {R}notes.txt)"),
        ("a.md", f"written to {T}report.md"),
        ("a.md", f"[paper](..{_S}shared{_S}paper/x.txt)"),
        ("a.yaml", f"# gains as in shared{_S}docs/equations.md"),
        ("Makefile", f"\tcp x {W}main/y"),
        ("a.py", f'"""Doc, see {T}x.md."""\n'),
        ("a.py", f"x = 1  # from {T}bash_jobs\n"),
        ("a.py", f'p = "{W}x"\n'),
        ("a.toml", f'path = "file://{W}x"'),
    ],
)
def test_flags_machine_paths(name, text):
    assert machine_paths(name, text)


@pytest.mark.parametrize(
    ("name", "text"),
    [
        ("a.md", "see `docs/equations.md` or [equations.md](equations.md)"),
        ("a.md", f"runs{W}x and https://example.org{W}y and ~{W}z"),
        ("a.md", f"a {T[:-1]} folder, tmp_path, {_S}tmpfs"),
        ("a.py", f'out = Path("{T}x")  # written by the test\n'),
        ("a.py", f'"""Uses tmp_path, never {T[:-1]}."""\n'),
        ("a.yaml", "base: ../scenarios/lateral.yaml"),
        ("a.md", "the shared base of the configs; shared_docs"),
    ],
)
def test_leaves_legitimate_text_alone(name, text):
    assert not machine_paths(name, text)
