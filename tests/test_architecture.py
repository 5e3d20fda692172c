"""The layout is the design: imports run one way, from the CLIs down to the pure packages.

Read from the source (every ``import``, also those inside functions), so a lazy import does
not hide a dependency. docs/architecture.md draws the same layers.
"""

from __future__ import annotations

import ast
import warnings
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("harness", "aapf_pid", "baselines")
# Cohesion first: a module past WARN_LINES is named in the test report, so its next change asks
# whether it holds one concept; past MAX_LINES it fails, a module no reader can keep in view.
WARN_LINES = 400
MAX_LINES = 600

# A harness subpackage may import only the ones listed (and itself). The order is the one of
# docs/architecture.md: edges (cli) over the report and the batch tools, over the API, over
# outputs and the simulation, over the blocks (controllers, backends, wind), over configuration and
# the pure tables. The airframe workshop and the loop design sit beside the studies: built on
# the flight models, used by aapf-aircraft only (tests/test_run_imports.py: a run never imports them).
ALLOWED = {
    "cli": {"*"},
    "airframes": {"backends", "core"},
    "autopilot": {"backends", "core"},
    "report": {"bench", "api", "tune", "sweep", "sim", "outputs", "metrics", "config", "controllers", "wind",
               "backends", "core"},
    # the scenarios as Gymnasium environments: the plain run's pipeline with its outer loop outside
    "gym": {"api", "sim", "outputs", "metrics", "config", "controllers", "wind", "backends", "core"},
    "bench": {"api", "tune", "sweep", "sim", "outputs", "metrics", "config", "controllers", "wind", "backends",
              "core"},
    "tune": {"api", "sweep", "sim", "outputs", "metrics", "config", "controllers", "wind", "backends", "core"},
    "sweep": {"api", "sim", "outputs", "metrics", "config", "controllers", "wind", "backends", "core"},
    "api": {"sim", "outputs", "metrics", "config", "controllers", "wind", "backends", "core"},
    "outputs": {"sim", "metrics", "config", "controllers", "wind", "backends", "core"},
    "sim": {"metrics", "config", "controllers", "wind", "backends", "core"},
    "config": {"controllers", "wind", "backends", "metrics", "core"},
    "controllers": {"backends", "core"},  # backends.base: the Limits message type
    "backends": {"core"},
    "wind": {"core"},
    "metrics": {"backends", "core"},  # backends.base: the TrimReport type a summary holds
    "core": set(),
}

def _modules() -> dict[str, Path]:
    out = {}
    for pkg in PACKAGES:
        for path in (ROOT / pkg).rglob("*.py"):
            parts = path.relative_to(ROOT).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            out[name] = path
    return out


MODULES = _modules()


def _imports(path: Path, name: str) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = set()
    pkg = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = pkg.split(".")[: len(pkg.split(".")) - node.level + 1]
                base = ".".join(up + ([base] if base else []))
            found.add(base)
            found |= {f"{base}.{a.name}" for a in node.names if f"{base}.{a.name}" in MODULES}
    return found


def _subpackage(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def test_the_pure_packages_import_no_harness():
    bad = [(m, i) for m, p in MODULES.items() if m.split(".")[0] in ("aapf_pid", "baselines")
           for i in _imports(p, m) if i.split(".")[0] in ("harness", "jsbsim", "yaml", "pandas", "matplotlib")]
    assert not bad, bad


def test_only_the_adapter_imports_jsbsim():
    bad = [m for m, p in MODULES.items() if any(i.split(".")[0] == "jsbsim" for i in _imports(p, m))]
    assert bad == ["harness.backends.jsbsim"], bad


@pytest.mark.parametrize("module", sorted(m for m in MODULES if m.startswith("harness.")))
def test_imports_run_down_the_layers(module):
    sub = _subpackage(module)
    allowed = ALLOWED.get(sub)
    assert allowed is not None, f"{module}: subpackage {sub!r} is not placed in the layers (docs/architecture.md)"
    for imp in _imports(MODULES[module], module):
        if not imp.startswith("harness.") or "*" in allowed:
            continue
        target = _subpackage(imp)
        assert target == sub or target in allowed, f"{module} imports {imp}: {sub} may not depend on {target}"


def test_no_module_import_cycle():
    graph = {m: {i for i in _imports(p, m) if i in MODULES and i != m} for m, p in MODULES.items()}
    # a package's __init__ re-exporting its own modules is not a cycle of the design
    for m in graph:
        graph[m] = {i for i in graph[m] if not (MODULES[i].name == "__init__.py" and m.startswith(i + "."))}
    index, low, stack, on, cycles, counter = {}, {}, [], set(), [], [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    assert not cycles, f"import cycles: {cycles}"


def _sizes(lines: dict[str, int]) -> tuple[dict[str, int], dict[str, int]]:
    """The modules over :data:`WARN_LINES` (to warn of) and over :data:`MAX_LINES` (to fail)."""
    return ({m: n for m, n in lines.items() if WARN_LINES < n <= MAX_LINES},
            {m: n for m, n in lines.items() if n > MAX_LINES})


def test_no_module_is_over_600_lines_and_those_over_400_are_named():
    lines = {m: len(p.read_text(encoding="utf-8").splitlines()) for m, p in MODULES.items()}
    long, too_long = _sizes(lines)
    for m, n in sorted(long.items()):
        warnings.warn(f"{m}: {n} lines (over {WARN_LINES}): one concept still?", UserWarning, stacklevel=1)
    assert not too_long, f"over {MAX_LINES} lines: {too_long}"


@pytest.mark.parametrize(("n", "warned", "failed"), [(400, False, False), (401, True, False),
                                                     (600, True, False), (601, False, True)])
def test_the_size_rule_warns_past_400_and_fails_past_600(n, warned, failed):
    long, too_long = _sizes({"harness.some.module": n})
    assert ("harness.some.module" in long, "harness.some.module" in too_long) == (warned, failed)
