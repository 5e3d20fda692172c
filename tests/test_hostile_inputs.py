"""Hostile input (files and faults: tests/test_hostile_files.py): a test per cause, each one line
and a bounded amount of work.

Each test names the cause it holds: the loader's limits (file size, nesting, alias expansion,
long numbers), gust validation linear in the gusts, the documented ranges (rates, duration,
seeds, grid size), nonsense that must not fly (a gust direction of 1e308, a point mass
stepped past its time constant, a failed trim, an empty metrics window, ``expect`` with
min > max, a datalink slower than the flight, duplicate follower names) and seeds that gave
the same turbulence. The property-based fuzz of the same loaders is tests/test_fuzz_loaders.py.
"""

from __future__ import annotations

import json
import math
import resource
import subprocess
import sys
from pathlib import Path

import pytest

from harness.cli.run import main as run_main
from harness.cli.sweep import main as sweep_main
from harness.config import ScenarioError, apply_overrides, load_scenario, read_yaml, scenario_from_dict
from harness.sweep import SweepError, load_sweep

ROOT = Path(__file__).resolve().parent.parent
POINT_MASS = {"duration_s": 5, "backend": {"type": "point_mass"}, "metrics": {"window_start_s": 0}}

# A 342-byte "billion laughs": 9 levels of 9 aliases, 9^9 = 387 million strings once expanded.
BOMB = "a: &a [lol,lol,lol,lol,lol,lol,lol,lol,lol]\n" + "".join(
    f"{c}: &{c} [{','.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi", strict=True))


def _one_line_error(capsys, code: int, needle: str) -> str:
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and needle in err and "Traceback" not in err, err
    return err


def _limited(args: list[str], timeout_s: float = 60.0) -> subprocess.CompletedProcess:
    """A command in a child process with 2 GB of address space, so an unbounded one fails fast."""
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))

    return subprocess.run([sys.executable, "-m", *args], capture_output=True, text=True, timeout=timeout_s,
                          preexec_fn=limit, cwd=ROOT)


# --- the loader's limits ---------------------------------------------------------------------------


def test_dev_zero_as_a_scenario_is_one_line_not_a_memory_error():
    proc = _limited(["harness.cli.run", "/dev/zero", "--no-plots"])
    assert proc.returncode == 2, proc.stderr[-300:]
    assert proc.stderr.strip() == "aapf-run: error: /dev/zero: larger than 1048576 bytes (a YAML file of this " \
                                  "project is a few kB)"


def test_a_file_over_the_size_limit_is_refused_unread(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_text("#" * (2 << 20) + "\n")  # 2 MiB of comment: an empty document, were it read
    with pytest.raises(ScenarioError, match="larger than 1048576 bytes"):
        read_yaml(big)


def test_alias_bomb_is_refused_before_anything_expands_it(tmp_path, capsys):
    path = tmp_path / "bomb.yaml"
    path.write_text(BOMB)
    assert len(BOMB) < 348
    with pytest.raises(ScenarioError, match="more than 100000 values once its aliases are expanded"):
        read_yaml(path)
    err = _one_line_error(capsys, run_main([str(path), "--no-plots"]), "aliases are expanded")
    assert err.startswith("aapf-run: error: ")


def test_alias_bomb_in_a_sweep_grid_never_reaches_the_run_id_hash(tmp_path):
    (tmp_path / "base.yaml").write_text("duration_s: 5\n")
    sweep = tmp_path / "sw.yaml"
    sweep.write_text(BOMB + "base: base.yaml\ngrid: {description: [*i]}\n")
    with pytest.raises(SweepError, match="aliases are expanded"):
        load_sweep(sweep)


def test_an_alias_that_contains_itself_is_refused(tmp_path):
    path = tmp_path / "loop.yaml"
    path.write_text("a: &a [1, *a]\n")
    with pytest.raises(ScenarioError, match="contains itself"):
        read_yaml(path)


def test_small_anchors_and_merges_still_load(tmp_path):
    path = tmp_path / "merge.yaml"
    path.write_text("g: &g {direction: tailwind, amplitude_mps: 1, start_s: 10}\ngusts: [*g, {<<: *g, start_s: 20}]\n")
    data = read_yaml(path)
    assert data["gusts"][1] == {"direction": "tailwind", "amplitude_mps": 1, "start_s": 20}


@pytest.mark.parametrize("text", ["a: " + "[" * 5000 + "]" * 5000, "a: " + "{b: " * 5000 + "1" + "}" * 5000,
                                  "\n".join(" " * i + "a:" for i in range(500)) + " 1"])
def test_deep_nesting_is_one_line_not_a_recursion_error(tmp_path, text):
    path = tmp_path / "deep.yaml"
    path.write_text(text + "\n")
    with pytest.raises(ScenarioError, match="nested deeper than 32 levels"):
        read_yaml(path)


def test_nesting_through_aliases_counts_as_expanded(tmp_path):
    a = "[" * 20 + "1" + "]" * 20
    path = tmp_path / "chain.yaml"
    path.write_text(f"x: &x {a}\ny: &y {'[' * 20}*x{']' * 20}\n")  # 41 levels once y is expanded
    with pytest.raises(ScenarioError, match="through an alias"):
        read_yaml(path)


def test_a_deep_set_path_is_one_line(short_yaml, capsys):
    code = run_main([str(short_yaml), "--no-plots", "--set", "a" + ".a" * 5000 + "=1"])
    _one_line_error(capsys, code, "more than 32 parts")
    with pytest.raises(ScenarioError, match="more than 32 parts"):
        apply_overrides({}, [("a" + ".a" * 5000, 1)])


@pytest.mark.parametrize("number", ["9" * 5000, "1" + ":59" * 20000, "0x" + "f" * 3000, "1." + "0" * 5000 + "1"])
def test_a_number_too_long_to_read_in_bounded_time_is_refused(tmp_path, capsys, number):
    path = tmp_path / "num.yaml"
    path.write_text(f"seed: {number}\n")
    _one_line_error(capsys, run_main([str(path), "--no-plots"]), "a number of")


def test_a_huge_set_value_is_one_line(short_yaml, capsys):
    code = run_main([str(short_yaml), "--no-plots", "--set", "seed=" + "7" * 5000])
    _one_line_error(capsys, code, "--set seed: a number of 5000 characters")


# --- gust validation is linear in the gusts ---------------------------------------------------------


def test_forty_gusts_validate_at_once():
    """One pass over the gusts, not the 2^n subsets (which took 13 s for 20 and never ended for 40)."""
    gusts = [{"direction": "lateral_from_left" if i % 2 else "lateral_from_right", "amplitude_mps": 1,
              "start_s": 1 + i, "reverse_s": 50 + i} for i in range(40)]
    proc = subprocess.run([sys.executable, "-c", "import json,sys\nfrom harness.config import scenario_from_dict\n"
                           "print(len(scenario_from_dict(json.loads(sys.argv[1])).gusts))",
                           json.dumps({"duration_s": 100, "gusts": gusts})],
                          capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert proc.stdout.strip() == "40", proc.stderr[-300:]


def test_gusts_are_checked_as_they_blow_not_as_every_subset():
    """A tailwind and a headwind of 7 m/s starting together cancel: the point's 15 m/s needs
    15 m/s, inside 10-20 m/s. The old check also tried the tailwind alone (8 m/s needed)."""
    both = {"amplitude_mps": 7, "start_s": 10}
    s = scenario_from_dict({"gusts": [{"direction": "tailwind", **both}, {"direction": "headwind", **both}]})
    assert len(s.gusts) == 2
    with pytest.raises(ScenarioError, match=r"gusts.1.amplitude_mps: needs an airspeed of 1.0 m/s at 30 s"):
        scenario_from_dict({"gusts": [{"direction": "tailwind", **both},  # the headwind reversed: 14 m/s of tailwind
                                      {"direction": "headwind", **both, "reverse_s": 30}]})


# --- ranges -----------------------------------------------------------------------------------------


@pytest.mark.parametrize("overrides,needle", [
    ({"sim_rate_hz": 1e9, "controller_rate_hz": 40}, "sim_rate_hz: Input should be less than or equal to 1000"),
    ({"sim_rate_hz": 0.001, "controller_rate_hz": 0.001}, "sim_rate_hz: Input should be greater than or equal to 1"),
    ({"sim_rate_hz": 20, "controller_rate_hz": 20}, "sim_rate_hz: below the 40 Hz the JSBSim models fly at"),
    ({"duration_s": 7200}, "duration_s: more than 3600 s (one hour); set allow_long_run: true"),
    ({"duration_s": 1e6}, "duration_s: Input should be less than or equal to 86400"),
    ({"gusts.0.amplitude_mps": 1e6}, "gusts.0.amplitude_mps: Input should be less than or equal to 50"),
    ({"seed": 2**31 - 2}, "seed: Input should be less than or equal to 2147483645"),
    ({"leader.north_m": 1e300}, "leader.north_m: Input should be less than or equal to 100000"),
    ({"uav.airspeed_mps": 1e300, "limits.airspeed_max_mps": 1e300}, "Input should be less than or equal to 100"),
])
def test_numeric_ranges_refuse_in_one_line(overrides, needle):
    raw = {"duration_s": 60, "gusts": [{"direction": "tailwind", "amplitude_mps": 1, "start_s": 10}]}
    with pytest.raises(ScenarioError) as err:
        scenario_from_dict(apply_overrides(raw, list(overrides.items())))
    assert needle in str(err.value) and "\n" not in str(err.value)


def test_sim_rate_of_a_thousandth_hz_is_named_not_a_propeller_failure(short_yaml, capsys):
    code = run_main([str(short_yaml), "--no-plots", "--set", "sim_rate_hz=0.001", "--set", "controller_rate_hz=0.001"])
    err = _one_line_error(capsys, code, "sim_rate_hz")
    assert "propeller" not in err


def test_allow_long_run_lifts_the_duration_cap_and_keeps_the_hash_of_the_rest():
    s = scenario_from_dict({"duration_s": 7200, "allow_long_run": True, **{k: v for k, v in POINT_MASS.items()
                                                                            if k != "duration_s"}})
    assert s.duration_s == 7200 and s.canonical_dict()["allow_long_run"] is True
    assert "allow_long_run" not in scenario_from_dict({}).canonical_dict()  # off: the hash of old scenarios


def test_a_grid_of_ten_to_the_eight_runs_is_refused_before_it_is_expanded(tmp_path, capsys):
    (tmp_path / "base.yaml").write_text("duration_s: 5\n")
    values = list(range(10))
    grid = {f"controller.{k}": values for k in ("alpha", "beta", "gamma", "epsilon", "delta_iy", "delta_iz",
                                                 "delta_dy", "delta_dz")}
    sweep = tmp_path / "grid.yaml"
    sweep.write_text(json.dumps({"base": "base.yaml", "grid": grid}))
    code = sweep_main([str(sweep), "--dry-run"])
    err = _one_line_error(capsys, code, "100000000 runs, more than max_runs (100000); set max_runs: 100000000")
    assert err.startswith("aapf-sweep: error: ")


def test_workers_beyond_the_limit_are_refused(tmp_path, capsys):
    (tmp_path / "base.yaml").write_text("duration_s: 5\n")
    sweep = tmp_path / "one.yaml"
    sweep.write_text("base: base.yaml\n")
    _one_line_error(capsys, sweep_main([str(sweep), "--workers", "1000000", "--out", str(tmp_path / "o.csv")]),
                    "--workers: must be within 0..256")


# --- nonsense that flew -----------------------------------------------------------------------------


def test_a_gust_direction_of_1e308_blows_like_its_unit_vector():
    from harness.wind import WindState
    from harness.wind.one_minus_cosine import GustField

    ORIGIN = (0.0, 0.0, -150.0)

    def wind(direction):
        s = scenario_from_dict({"gusts": [{"direction_ned": direction, "amplitude_mps": 3, "start_s": 1}]})
        field = GustField(s.gusts, lambda t: 0.0)
        for k in range(400):
            out = field.advance(WindState(k * 0.01, 0.01, ORIGIN, 15.0))
        return out

    assert wind([1e308, 1e308, 0]) == wind([1, 1, 0]) and wind([1, 1, 0])[0] > 2.0
    assert wind([1e-200, 0, 0]) == wind([1, 0, 0])


def test_a_point_mass_time_constant_below_the_step_is_refused():
    with pytest.raises(ScenarioError, match=r"backend.roll_tau_s: below the time step 1/sim_rate_hz = 0.5 s"):
        scenario_from_dict({**POINT_MASS, "sim_rate_hz": 2, "controller_rate_hz": 1})


def test_a_failed_trim_is_never_ok_on_the_point_mass_seam(tmp_path):
    """The loop's rule, on a backend whose trim fails: the run is lost at 0 s, not flown as ok."""
    from harness.backends.base import TrimReport
    from harness.backends.point_mass import FakeBackend
    from harness.sim.loop import run_scenario

    class Untrimmable(FakeBackend):
        def initialize(self, ic, limits):
            super().initialize(ic, limits)
            return TrimReport(ok=False, airspeed_mps=ic.airspeed_mps, alpha_rad=0.0, pitch_rad=0.0, throttle=0.0,
                              elevator_norm=0.0, message="no steady state")

    res = run_scenario(scenario_from_dict(POINT_MASS), backend=Untrimmable(sim_rate_hz=120.0))
    assert res.status == "diverged" and res.summary["status"] != "ok"
    assert (res.divergence.time_s, res.divergence.cause) == (0.0, "trim failed: no steady state")
    assert len(res.timeseries) == 1


def test_a_failed_jsbsim_trim_is_never_ok():
    """4 m/s is below what the Zagi can trim at: JSBSim's trim fails, and the run says so. The
    loader refuses 4 m/s (outside the Zagi's envelope, docs/limits.md), so the scenario is
    changed after validation: the run itself must still never call a failed trim ok."""
    from harness.sim.loop import run_scenario

    s = load_scenario(ROOT / "scenarios" / "lateral.yaml", {"duration_s": 5, "gusts": []})
    s = s.model_copy(update={"uav": s.uav.model_copy(update={"airspeed_mps": 4.0}),
                             "limits": s.limits.model_copy(update={"airspeed_min_mps": 2.0})})
    res = run_scenario(s)
    assert not res.trim.ok and res.status == "diverged"
    assert res.divergence.time_s == 0.0 and res.divergence.cause.startswith(
        "trim failed: JSBSim trim failed: wdot/alpha would not trim at 4 m/s")


def test_a_metrics_window_after_the_flight_is_flagged(tmp_path, capsys):
    """Not refused (a paper scenario flown short keeps its 40 s window), but never a silent n/a."""
    path = tmp_path / "short.yaml"
    path.write_text(json.dumps({**POINT_MASS, "metrics": {"window_start_s": 40}}))
    code = run_main([str(path), "--no-plots", "--quiet", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert code == 0 and err == ("aapf-run: warning: metrics.window_start_s 40 s is after the flight's last update "
                                 "at 5 s: the window's figures are n/a")
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["warnings"] == [err.removeprefix("aapf-run: warning: ")] and summary["rms_error_3d_m"] is None


@pytest.mark.parametrize("metrics,needle", [
    ({"window_start_s": 5, "window_end_s": 5}, "metrics.window_end_s: an empty window"),
    ({"window_start_s": 5.01, "window_end_s": 5.02}, "no controller update between"),
])
def test_an_empty_metrics_window_is_refused(metrics, needle):
    with pytest.raises(ScenarioError, match=needle):
        scenario_from_dict({"duration_s": 20, "metrics": metrics})


def test_expect_with_min_above_max_is_refused():
    with pytest.raises(ScenarioError, match=r"expect.rms_error_y_m.min: above max \(1\): no value can meet both"):
        scenario_from_dict({"expect": {"rms_error_y_m": {"min": 2, "max": 1}}})


def test_a_datalink_latency_longer_than_the_flight_is_refused():
    with pytest.raises(ScenarioError, match="formation.datalink.latency_s: no message would arrive"):
        scenario_from_dict({**POINT_MASS, "followers": [{}], "formation": {"datalink": {"latency_s": 6}}})


@pytest.mark.parametrize("followers", [[{"name": "a"}, {"name": "a"}], [{"name": "follower_2"}, {}]])
def test_duplicate_follower_names_are_refused(followers):
    with pytest.raises(ScenarioError, match=r"followers.1.name: the name of followers.0 too"):
        scenario_from_dict({**POINT_MASS, "followers": followers})


def test_a_degree_that_underflows_to_zero_radians_is_refused():
    with pytest.raises(ScenarioError, match="controller.heading_offset_max_deg"):
        scenario_from_dict({"controller": {"type": "linear_pid", "heading_offset_max_deg": 5e-324}})


# --- seeds ------------------------------------------------------------------------------------------


def test_jsbsim_seeds_are_one_to_one_and_keep_every_seed_from_one():
    """JSBSim's engine starts at seed mod (2^31 - 1), 0 read as 1, and every double from 2^31 on
    cast to INT_MIN (1 again): seeds 0 and 1, and all from 2^31 - 1, flew the same turbulence."""
    from harness.backends.seeds import SEED_MAX, jsbsim_seed

    starts = [jsbsim_seed(s) for s in (0, 1, 2, 3, SEED_MAX - 1, SEED_MAX)]
    assert starts == [2**31 - 2, 1, 2, 3, 2**31 - 4, 2**31 - 3]
    assert all(1 <= x <= 2**31 - 2 for x in starts) and len(set(starts)) == len(starts)
    assert all(jsbsim_seed(s) == s for s in range(1, 10_000))  # every shipped seed flies as before
    with pytest.raises(ScenarioError, match="seed"):
        scenario_from_dict({"seed": SEED_MAX + 1})


def test_seeds_zero_and_one_fly_different_turbulence():
    from harness.sim.loop import run_scenario

    def wind(seed):
        s = scenario_from_dict({"duration_s": 2, "seed": seed, "metrics": {"window_start_s": 0},
                                "turbulence": {"kind": "milspec", "windspeed_20ft_mps": 7.5, "severity": 4}})
        return run_scenario(s).timeseries[["wind_north_mps", "wind_east_mps", "wind_down_mps"]].to_numpy()

    w0, w1 = wind(0), wind(1)
    assert not (w0 == w1).all() and math.isfinite(float(abs(w0).max()))


@pytest.mark.parametrize("heldout", sorted(ROOT.glob("tunes/*/heldout.yaml")), ids=lambda p: p.parent.name)
def test_the_held_out_families_hold_distinct_samples(heldout):
    """Within each family, no two runs of one controller fly the same: the scenario with its
    seed as JSBSim's engine sees it (the seed matters only with turbulence on)."""
    from harness.backends.seeds import jsbsim_seed
    from harness.sweep import expand, sweep_from_dict
    from harness.tune.evaluate import load_evaluation, sweep_dict

    runs = expand(sweep_from_dict(sweep_dict(load_evaluation(heldout)), root=heldout.parent))
    seen: dict[tuple[str, str, str], str] = {}
    for r in runs:
        family, _case, _seed, controller = r.label.split(" | ")
        flight = r.scenario.canonical_dict()
        turbulent = flight["turbulence"]["kind"] != "none"
        flight["seed"] = jsbsim_seed(flight["seed"]) if turbulent else None
        flight["name"] = None
        key = (family, controller, json.dumps(flight, sort_keys=True))
        assert key not in seen, f"{r.label} flies as {seen[key]}"
        seen[key] = r.label
    assert len(seen) == len(runs) > 0


# --- the ranges are documented ----------------------------------------------------------------------


def _numeric_leaves(model, prefix=""):
    """The dotted path of every int/float field of ``model``, through its sub-models."""
    import typing

    from pydantic import BaseModel

    for name, f in model.model_fields.items():
        key = prefix + (f.alias or name)
        if key in ("controller", "backend"):  # their own models, documented with them
            continue
        stack, number, subs = [f.annotation], False, []
        while stack:
            a = stack.pop()
            if a in (float, int):
                number = True
            elif isinstance(a, type) and issubclass(a, BaseModel):
                subs.append(a)
            else:
                stack.extend(typing.get_args(a))
        if number and not subs:
            yield key
        for sub in subs:
            yield from _numeric_leaves(sub, key + ".")


def test_every_numeric_scenario_field_has_its_range_in_docs_limits():
    from harness.config.scenario import Scenario

    doc = (ROOT / "docs" / "limits.md").read_text(encoding="utf-8")
    leaves = set(_numeric_leaves(Scenario))
    assert {"duration_s", "sim_rate_hz", "seed", "gusts.amplitude_mps", "formation.datalink.latency_s"} <= leaves
    missing = sorted(k for k in leaves if f"| `{k}` |" not in doc)
    assert not missing, f"docs/limits.md lacks the range of {missing}"


def test_a_vertical_wind_beyond_the_pitch_limit_is_refused_naming_the_gust():
    """Holding height against a vertical wind w needs a climb (or descent) of asin(|w| / V_max)
    relative to the air: 6 m/s at 20 m/s is 17.5 deg, beyond the 15 deg limit; 5 m/s is 14.5 deg."""
    gust = {"amplitude_mps": 6, "start_s": 10}
    with pytest.raises(ScenarioError, match=(r"^gusts.0.amplitude_mps: 6 m/s down at 10 s needs a 17.5 deg climb "
                                             r"at 20 m/s, beyond limits.pitch_deg 15, got 6")):
        scenario_from_dict({"gusts": [{"direction": "downdraft", **gust}]})
    with pytest.raises(ScenarioError, match=r"gusts.1.amplitude_mps: 6 m/s up at 10 s needs a 17.5 deg descent"):
        scenario_from_dict({"gusts": [{"direction": "headwind", "amplitude_mps": 1, "start_s": 5},
                                      {"direction_ned": [0, 0, -1], **gust}]})
    # the wind as it blows, not each gust alone: 4 m/s down, reversed to 4 m/s up at 20 s, then
    # 6 m/s more down at 30 s is 2 m/s down in all (6 m/s alone would be refused)
    ok = {"gusts": [{"direction": "downdraft", "amplitude_mps": 4, "start_s": 10, "reverse_s": 20},
                    {"direction": "downdraft", "amplitude_mps": 6, "start_s": 30}]}
    assert len(scenario_from_dict(ok).gusts) == 2
    assert scenario_from_dict({"gusts": [{"direction": "downdraft", **gust, "amplitude_mps": 5}]}).gusts
    assert scenario_from_dict({"gusts": [{"direction": "updraft", **gust}], "limits": {"pitch_deg": 20}}).gusts
    # a slanted gust counts by its vertical component: 8 m/s at 45 deg down is 5.66 m/s down
    with pytest.raises(ScenarioError, match=r"5.66 m/s down at 10 s needs a 16.4 deg climb"):
        scenario_from_dict({"gusts": [{"direction_ned": [1, 0, 1], **gust, "amplitude_mps": 8}]})
