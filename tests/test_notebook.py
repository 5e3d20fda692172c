"""examples/quickstart.ipynb and examples/gym.ipynb: kept in git without outputs, and executed here
as a user would run them (nbclient, a Jupyter kernel of this Python, from the examples/ folder), so
that they cannot rot."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "examples" / "quickstart.ipynb"
GYM_NOTEBOOK = ROOT / "examples" / "gym.ipynb"


@pytest.mark.parametrize("notebook", [NOTEBOOK, GYM_NOTEBOOK], ids=lambda p: p.name)
def test_the_notebook_is_stored_without_outputs(notebook: Path) -> None:
    nb = json.loads(notebook.read_text(encoding="utf-8"))
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert code
    assert [(c["outputs"], c["execution_count"]) for c in code] == [([], None)] * len(code)
    assert all(not c.get("metadata") for c in nb["cells"])  # no execution times, no collapsed state
    assert set(nb["metadata"]) <= {"kernelspec", "language_info"}


def test_the_notebook_runs_top_to_bottom() -> None:
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    t0 = time.perf_counter()
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(NOTEBOOK.parent)}}).execute()
    wall = time.perf_counter() - t0
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert text.startswith("ok ")  # the flight
    assert "{'ok': 3, 'diverged': 0, 'error': 0}" in text  # the sweep: three rows
    assert "aapf_pid  linear_pid" in text  # the comparison table
    assert sum(1 for o in outputs if "image/png" in o.get("data", {})) == 3  # errors, sweep, comparison
    print(f"quickstart.ipynb executed in {wall:.1f} s")


def test_the_gym_notebook_runs_top_to_bottom() -> None:
    pytest.importorskip("gymnasium")
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.read(GYM_NOTEBOOK, as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(GYM_NOTEBOOK.parent)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert text.startswith("(15,) observation: error_x_m, error_y_m, error_z_m")
    assert "4001 steps, return " in text and "truncated True" in text  # the whole 100 s episode
    assert "bit for bit: True" in text
    assert sum(1 for o in outputs if "image/png" in o.get("data", {})) == 1  # the episode's error
