"""Property-based fuzz of every loader: generated YAML documents and ``--set`` values
through the scenario, sweep and tune loaders, by the real command-line entry functions where
they can run in this process. Whatever the input: no traceback, one line, exit 0, 1 or 2.

The documents are built from the real keys (so that many get deep into validation) with
hostile values: extreme and non-finite numbers, huge integers, wrong types, nesting, anchors
and aliases, long strings, and raw YAML-ish text. A valid scenario is flown for 0.2 s on the
point mass (``--set`` after the document's own), so exit 0 and 1 are reached too. Each example
has a generous deadline (bounded work is the point: a hang is a failure), and the whole
file runs in about half a minute.
"""

from __future__ import annotations

import datetime
import itertools
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st

from harness.cli.run import main as run_main
from harness.cli.sweep import main as sweep_main
from harness.cli.tune import main as tune_main

FUZZ = settings(max_examples=40, deadline=datetime.timedelta(seconds=20), derandomize=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
FLY_SHORT = ["--set", "duration_s=0.2", "--set", "backend.type=point_mass", "--set", "metrics.window_start_s=0",
             "--set", "followers=[]", "--set", "gusts=[]", "--set", "leader.type=virtual"]

SCENARIO_KEYS = ["name", "duration_s", "sim_rate_hz", "controller_rate_hz", "seed", "aircraft", "leader", "uav",
                 "controller", "backend", "limits", "gusts", "turbulence", "metrics", "divergence", "expect",
                 "followers", "formation", "origin", "autopilot", "allow_long_run"]
INNER_KEYS = ["alpha", "gamma", "type", "amplitude_mps", "start_s", "reverse_s", "direction", "direction_ned",
              "north_m", "course_deg", "speed", "final_mps", "segments", "window_start_s", "window_end_s", "min",
              "max", "kind", "severity", "roll_deg", "airspeed_max_mps", "latency_s", "name", "datalink",
              "roll_tau_s", "rate_hz", "x_form", "tuning", "along_track_m", "airspeed_mps"]
SWEEP_KEYS = ["name", "base", "set", "cases", "grid", "random", "max_runs", "label", "n", "seed", "method",
              "params", "min", "max", "scale", "integer", "choices", "controller.gamma", "duration_s"]
TUNE_KEYS = ["name", "space", "start", "training", "objective", "sampler", "pruner", "trials", "controller",
             "base", "cases", "seeds", "label", "set", "metric", "worst_weight", "failure_value", "min", "max",
             "controller.gamma", "seed", "type", "startup_trials", "aircraft"]

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-(2**70), 2**70),
    st.sampled_from([0, -1, 1, 1e308, -1e308, 5e-324, 1e-300, 2**31 - 1, 2**31, 2**63, 10**30, 0.001, 1e9, 40, 120]),
)
scalars = st.one_of(numbers, st.booleans(), st.none(), st.text(max_size=20),
                    st.sampled_from(["tailwind", "point_mass", "milspec", "zagi", "normalized", "linear_pid", "x"]))


def documents(keys: list[str]) -> st.SearchStrategy:
    inner = st.sampled_from(INNER_KEYS + keys) | st.text(max_size=8)
    return st.recursive(
        scalars,
        lambda kids: st.lists(kids, max_size=4) | st.dictionaries(inner, kids, max_size=5),
        max_leaves=25,
    ).flatmap(lambda v: st.dictionaries(st.sampled_from(keys), st.just(v) | scalars, max_size=4))


yaml_noise = st.text(alphabet=st.sampled_from(list("[]{}:,-&*!|>#'\"?%@`\n\t ab01.e+~<")), max_size=200)


def _yaml(doc) -> str:
    try:
        return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)
    except (yaml.YAMLError, ValueError, OverflowError):
        return "{}\n"


def _check(capsys, code: int) -> None:
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert code in (0, 1, 2), (code, err)
    assert "Traceback" not in err and "Traceback" not in captured.out, err
    assert len(err.splitlines()) <= 1, err  # --quiet: nothing but one line of error or status


_counter = itertools.count()


@pytest.fixture(scope="module")
def base(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("fuzz")
    (folder / "base.yaml").write_text("duration_s: 0.2\nbackend: {type: point_mass}\nmetrics: {window_start_s: 0}\n")
    return folder


def _fresh(folder: Path, text: str, suffix: str = ".yaml") -> Path:
    path = folder / f"doc{next(_counter)}{suffix}"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    return path


def _run(capsys, base: Path, path: Path, extra: list[str]) -> None:
    out = base / f"out{next(_counter)}"
    try:
        code = run_main([str(path), "--no-plots", "--quiet", "--out", str(out), *extra])
    except SystemExit as exc:  # argparse's own errors: exit 2, one line
        code = int(exc.code or 0)
    _check(capsys, code)


@FUZZ
@given(doc=documents(SCENARIO_KEYS))
def test_generated_scenarios_through_aapf_run(capsys, base, doc):
    _run(capsys, base, _fresh(base, _yaml(doc)), FLY_SHORT)


@FUZZ
@given(text=yaml_noise)
def test_yaml_noise_through_aapf_run(capsys, base, text):
    _run(capsys, base, _fresh(base, text), FLY_SHORT)


set_keys = st.lists(st.sampled_from(SCENARIO_KEYS + INNER_KEYS + ["gusts.0", "controller.gamma", "uav.airspeed_mps",
                                                                    "leader.segments.0.duration_s", "a" * 70]),
                    min_size=1, max_size=4).map(".".join)
set_values = st.one_of(yaml_noise, numbers.map(repr), st.sampled_from(
    ["[", "{a: 1", "&a [*a]", "1:2:3", "~", "", "0x" + "f" * 200, "1e400", ".inf", "!!binary x"]))


@FUZZ
@given(sets=st.lists(st.tuples(set_keys, set_values), max_size=3))
def test_generated_set_values_through_aapf_run(capsys, base, sets):
    extra = [a for key, value in sets for a in ("--set", f"{key}={value}")]
    _run(capsys, base, base / "base.yaml", extra + FLY_SHORT)


@FUZZ
@given(doc=documents(SWEEP_KEYS), noise=st.booleans() | st.none())
def test_generated_sweeps_through_aapf_sweep_dry_run(capsys, base, doc, noise):
    if noise is None:
        doc = {"base": "base.yaml", **doc}
    path = _fresh(base, _yaml(doc))
    try:
        code = sweep_main([str(path), "--dry-run", "--quiet"])
    except SystemExit as exc:
        code = int(exc.code or 0)
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert code in (0, 2) and "Traceback" not in err and len(err.splitlines()) <= 1, err


@FUZZ
@given(doc=documents(TUNE_KEYS))
def test_generated_tune_files_through_the_tune_loader(capsys, base, doc):
    """aapf-tune has no dry run: a valid file would start a study, so the loader it calls first
    is fuzzed; an invalid file through the command itself (exit 2 before anything flies)."""
    from harness.tune.spec import TuneError, load_tune

    doc = {"space": {"controller.gamma": {"min": 0.1, "max": 10}}, "training": {"base": "base.yaml",
                                                                                "cases": [{"label": "a"}]}, **doc}
    path = _fresh(base, _yaml(doc))
    try:
        load_tune(path)
    except TuneError as err:
        assert "\n" not in str(err)
        code = tune_main([str(path), "--quiet", "--out", str(base / f"t{next(_counter)}")])
        assert code == 2
        _check(capsys, code)


@pytest.mark.parametrize("args", [  # aapf-run's own are in tests/test_hostile_inputs.py
    ["harness.cli.sweep", "/dev/zero", "--dry-run"],
    ["harness.cli.tune", "/dev/zero"],
])
def test_subprocess_cases_are_one_line(args):
    import resource
    import subprocess
    import sys

    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))

    root = Path(__file__).resolve().parent.parent
    proc = subprocess.run([sys.executable, "-m", *args], capture_output=True, text=True, timeout=120,
                          preexec_fn=limit, cwd=root)
    assert proc.returncode == 2, proc.stderr[-400:]
    assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr, proc.stderr[-400:]
