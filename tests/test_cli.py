"""`aapf-run` end to end: outputs and every exit code."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from harness.cli.run import main

ROOT = Path(__file__).resolve().parent.parent

def _run_cli(args):
    return subprocess.run([sys.executable, "-m", "harness.cli.run", *map(str, args)], capture_output=True, text=True)


@pytest.mark.parametrize(
    "args,needle",
    [
        (["--set", "duration_s=-1"], "duration_s"),
        (["--set", "controller.gama=1"], "controller.gama: unknown key"),
        (["--set", "controller_rate_hz=50"], "controller_rate_hz"),
        (["--set", "aircraft=nothing"], "aircraft"),
        (["--set", "nonsense"], "KEY=VALUE"),
        (["--bogus-flag"], "unrecognized arguments"),
    ],
)
def test_bad_input_exits_2_with_one_line(short_yaml, args, needle):
    proc = _run_cli([short_yaml, *args, "--quiet"])
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr


def test_missing_and_malformed_files_exit_2(tmp_path):
    proc = _run_cli([tmp_path / "nope.yaml", "--quiet"])
    assert proc.returncode == 2 and "no such file" in proc.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1,\n")
    proc = _run_cli([bad, "--quiet"])
    assert proc.returncode == 2 and "malformed YAML" in proc.stderr and "Traceback" not in proc.stderr


def test_ok_run_writes_every_output(short_yaml, tmp_path, capsys):
    out = tmp_path / "out"
    assert main([str(short_yaml), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "rms_error_y_m" in printed
    for name in ("timeseries.csv", "summary.json", "errors.png", "track.png", "field.png"):
        assert (out / name).stat().st_size > 0, name
    df = pd.read_csv(out / "timeseries.csv")
    for col in ("time_s", "error_x_m", "error_y_m", "error_z_m", "leader_north_m", "uav_north_m", "uav_alt_m",
                "airspeed_mps", "groundspeed_mps", "roll_deg", "pitch_deg", "heading_deg", "heading_setpoint_deg",
                "pitch_setpoint_deg", "airspeed_setpoint_mps", "wind_north_mps", "wind_east_mps", "wind_down_mps",
                "throttle", "aileron_deg", "elevator_deg", "term_p_y"):
        assert col in df.columns, col
    assert len(df) == 20 * 40 + 1
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["versions"]["jsbsim"]
    assert len(summary["scenario_hash"]) == 64
    # The 3 m/s gust from the left (blowing east) shows in the applied wind.
    assert df.wind_east_mps.iloc[-1] == pytest.approx(3.0, abs=0.05)


def test_expect_failure_exits_1(short_yaml, tmp_path, capsys):
    code = main([str(short_yaml), "--out", str(tmp_path / "o"), "--no-plots", "--quiet",
                 "--set", "expect.rms_error_y_m.max=0.000001"])
    assert code == 1
    err = capsys.readouterr().err
    assert "expect failed: rms_error_y_m" in err
    assert not (tmp_path / "o" / "errors.png").exists()


def test_divergence_exits_1_and_still_writes(short_yaml, tmp_path, capsys):
    code = main([str(short_yaml), "--out", str(tmp_path / "d"), "--no-plots", "--quiet",
                 "--set", "divergence.max_error_m=2"])
    assert code == 1
    assert "diverged at 0.00 s: tracking error" in capsys.readouterr().err
    summary = json.loads((tmp_path / "d" / "summary.json").read_text())
    assert summary["status"] == "diverged" and "tracking error" in summary["cause"]
    assert (tmp_path / "d" / "timeseries.csv").exists()


def test_same_scenario_gives_byte_identical_csv(short_yaml, tmp_path):
    for d in ("a", "b"):
        assert main([str(short_yaml), "--out", str(tmp_path / d), "--no-plots", "--quiet"]) == 0
    assert (tmp_path / "a" / "timeseries.csv").read_bytes() == (tmp_path / "b" / "timeseries.csv").read_bytes()


def test_broken_aircraft_xml_exits_2_with_one_line(short_yaml, tmp_path):
    root = tmp_path / "root"
    (root / "aircraft" / "zagi").mkdir(parents=True)
    (root / "aircraft" / "zagi" / "zagi.xml").write_text("<fdm_config>\n")
    (root / "aircraft" / "zagi" / "aircraft.yaml").write_text((ROOT / "aircraft/zagi/aircraft.yaml").read_text())
    argv = [sys.executable, "-m", "harness.cli.run", str(short_yaml), "--quiet", "--out", str(tmp_path / "o")]
    env = {**__import__("os").environ, "AAPF_ROOT": str(root)}
    proc = subprocess.run(argv, capture_output=True, text=True, env=env)
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("aapf-run: error: aircraft: cannot load 'zagi'"), proc.stderr



@pytest.mark.parametrize("args, needle", [
    (["--workers", "-3"], "--workers: must be >= 0, got -3"),
    (["--workers", "x"], "--workers"),
    (["--out", "{file}/sub"], "--out: cannot create"),
])
def test_aapf_report_bad_input_exits_2_with_one_line_before_flying(tmp_path, capsys, args, needle):
    from harness.cli.report import main as report_main

    afile = tmp_path / "afile"
    afile.write_text("")
    args = [a.format(file=afile) for a in args]
    if "--out" not in args:
        args += ["--out", str(tmp_path / "report")]
    try:
        code = report_main(args)
    except SystemExit as exc:  # argparse's errors exit from inside parse_args
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2
    assert needle in err and err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "report" / "README.md").exists()


def test_a_run_too_long_for_memory_is_bad_input_in_one_line(short_yaml, tmp_path, capsys, monkeypatch):
    from harness import api

    def no_memory(*args, **kwargs):
        raise MemoryError

    monkeypatch.setattr(api, "run", no_memory)  # as np.arange does for duration_s: 1e9
    assert main([str(short_yaml), "--out", str(tmp_path / "o"), "--quiet", "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("aapf-run: error: duration_s: ") and "need more memory than there is" in err
    assert err.count("\n") == 1
