"""The race's outputs: leaderboard.csv, leaderboard.md, entries/<entry>.yaml, cost.json.

Every file is written under a temporary name and renamed (harness/outputs/owned.py), so an
interrupted write leaves the old file whole. Numbers are printed with fixed precision, so the
same runs give the same bytes; the wall and CPU times go to ``cost.json`` alone.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import platform
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from harness.bench import findings as F
from harness.bench.plan import BenchRun, penalised
from harness.bench.suite import Suite

ANSWER_OPEN, ANSWER_CLOSE = "<!-- answer -->", "<!-- /answer -->"  # what docs/reproduction/README.md quotes

CSV_COLUMNS = ("entry", "controller", "information", "aircraft", "case", "family", "seed", "split", "condition",
               "rms_error_3d_m", "max_error_3d_m", "capture_time_s", "regime", "meets_bounds", "status",
               "score_m", "tune_trials", "tune_objective", "run_id")


def _float(row: Mapping[str, str], key: str) -> float:
    try:
        return float(row.get(key) or "nan")
    except ValueError:
        return math.nan


def bounds_for(suite: Suite, family: str) -> dict[str, float]:
    """The bounds a run of ``family`` must meet: the family's own where it has them (they
    replace the suite's: a join-up from 150 m is judged by its capture time, not by 3 m), else the suite's."""
    own = suite.spec.test.bounds.get(family)
    return dict(own) if own is not None else dict(suite.spec.bounds)


def meets(values: Mapping[str, float], status: str, bounds: Mapping[str, float]) -> bool:
    """Whether a run finished and every bounded figure is finite and at most its bound."""
    if status != "ok":
        return False
    return all(math.isfinite(values.get(k, math.nan)) and values[k] <= b for k, b in bounds.items())


def leader_rows(suite: Suite, runs: Sequence[BenchRun], rows: Mapping[str, Mapping[str, str]],
                tuned: Mapping[str, Mapping[str, Any]]) -> list[F.LeaderRow]:
    failure = suite.spec.budget.objective.failure_value
    out = []
    for br in runs:
        e = suite.entry(br.entry)
        row = rows[br.spec.run_id]
        status = row.get("status", "error")
        b = bounds_for(suite, br.family)
        values = {k: _float(row, k) for k in {"rms_error_3d_m", "max_error_3d_m", "capture_time_s", *b}}
        t = tuned.get(e.name)
        out.append(F.LeaderRow(
            entry=e.name, controller=str(e.controller["type"]), information=e.information, aircraft=br.aircraft,
            case=br.case, family=br.family, seed=br.seed, split=br.split, condition=br.condition,
            rms_error_3d_m=values["rms_error_3d_m"], max_error_3d_m=values["max_error_3d_m"],
            capture_time_s=values["capture_time_s"], regime=row.get("regime", "") or "diverged",
            meets_bounds=meets(values, status, b), status=status,
            score_m=penalised(values["rms_error_3d_m"] if status == "ok" else math.nan, failure),
            tune_trials=int(t["finished"]) if t else 0,
            tune_objective=float(t["objective"]) if t else math.nan, run_id=br.spec.run_id))
    return out


def _cell(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v:.6g}"
    return str(v)


def csv_text(rows: Sequence[F.LeaderRow]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for r in rows:
        w.writerow([_cell(getattr(r, c)) for c in CSV_COLUMNS])
    return buf.getvalue()


def _fmt(v: float, digits: int = 3) -> str:
    return "n/a" if not math.isfinite(v) else f"{v:.{digits}g}"


def markdown(suite: Suite, rows: Sequence[F.LeaderRow], controllers: Mapping[str, Mapping[str, Any]],
             tuned: Mapping[str, Mapping[str, Any]]) -> str:
    """The page: every sentence from a rule of :mod:`harness.bench.findings`."""
    spec = suite.spec
    titles = {e.name: e.title for e in suite.entries}
    rs, seed = spec.bootstrap, spec.seed
    test_cases = sorted({r.key for r in rows if r.split == "test" and r.condition == F.NOMINAL})
    families = list(spec.test.families)
    budget = spec.budget
    out = [f"# Leaderboard: {suite.name}", "",
           f"Written by `aapf-bench {suite.path.name}` ({spec.description.strip() or 'the race'}); every sentence "
           f"below comes from a rule of `harness/bench/findings.py` applied to `leaderboard.csv`, and each rule "
           f"has a test that feeds it the opposite data. Figures of merit: docs/metrics.md; the protocol: "
           f"docs/benchmark.md.", "",
           "## The question", "",
           "Is there a test family where an AAPF-PID entry beats the best non-AAPF entry given the same "
           "information (the ratio of their geometric-mean RMS 3-D errors, with its paired bootstrap 95 % "
           "interval wholly below 1)?", ""]
    comps = F.question(rows, resamples=rs, seed=seed)
    out += [ANSWER_OPEN] + F.answer(comps, titles) + [""]
    out += [F.ranking_sentence(ac, F.ranking(rows, ac, resamples=rs, seed=seed), titles) for ac in spec.aircraft]
    out += [ANSWER_CLOSE, ""]
    out += ["| aircraft | family | AAPF entry | best rival, same information | ratio | 95 % interval | verdict |",
            "|---|---|---|---|---|---|---|"]
    for c in comps:
        if c.ratio is None:
            out.append(f"| {c.aircraft} | {c.family} | {titles[c.aapf]} | none ({c.information}) | | | |")
            continue
        verdict = "AAPF better" if c.ratio.below_one else "AAPF worse" if c.ratio.above_one else "not separated"
        out.append(f"| {c.aircraft} | {c.family} | {titles[c.aapf]} | {titles[c.rival or '']} | "
                   f"{c.ratio.value:.2f} | {c.ratio.low:.2f}-{c.ratio.high:.2f} | {verdict} |")
    out += ["", "## Ranking per aircraft (test split, nominal)", "",
            f"{len(test_cases)} test cases per aircraft in {len(families)} families ({', '.join(families)}), none "
            f"of them a training case (refused by flight hash). Score: the RMS 3-D error over the metrics window, "
            f"a failed run counting {budget.objective.failure_value:g} m; entries ranked by its geometric mean "
            f"over the cases; the ratio is to the best entry, with a paired bootstrap 95 % interval "
            f"({rs} resamples, seed {seed}); wins: cases where the entry has the lowest score; bounds: "
            f"{_bounds_text(spec.bounds)} (per family: {_family_bounds(spec.test.bounds)}); `tracking` in the "
            f"regime column says a run did not limit-cycle, `meets_bounds` whether it was good.", ""]
    for ac in spec.aircraft:
        ranked = F.ranking(rows, ac, resamples=rs, seed=seed)
        out += [F.ranking_sentence(ac, ranked, titles), "",
                "| rank | entry | information | geo. mean RMS 3-D [m] | mean [m] | ratio to best | 95 % interval "
                "| wins | bounds met |", "|---|---|---|---|---|---|---|---|---|"]
        info = {e.name: e.information for e in suite.entries}
        for i, r in enumerate(ranked, 1):
            out.append(f"| {i} | {titles[r.entry]} | {info[r.entry]} | {_fmt(r.score_m)} | {_fmt(r.mean_m)} | "
                       f"{r.ratio.value:.2f} | {r.ratio.low:.2f}-{r.ratio.high:.2f} | {r.wins}/{r.cases} | "
                       f"{r.meets}/{r.cases} |")
        out.append("")
    out += ["## Per family (geometric-mean RMS 3-D error [m], nominal test rows)", ""]
    for ac in spec.aircraft:
        out += [f"### {ac}", "", "| entry | " + " | ".join(families) + " |",
                "|---|" + "---|" * len(families)]
        per = {fam: {r.entry: r for r in F.ranking(rows, ac, resamples=rs, seed=seed, family=fam)} for fam in families}
        for e in suite.entries:
            cells = []
            for fam in families:
                got = per[fam].get(e.name)
                cells.append("" if got is None else (f"**{_fmt(got.score_m)}**" if got.ratio.value == 1.0 and got.wins
                                                     else _fmt(got.score_m)))
            out.append(f"| {e.title} | " + " | ".join(cells) + " |")
        out.append("")
    cap = [r for r in rows if r.split == "test" and r.condition == F.NOMINAL and "capture" in r.family]
    if cap:
        out += _capture_table(suite, cap, titles)
    rob = F.robustness(rows)
    if rob:
        out += ["## Robustness: every tuned number times its own factor", "",
                f"{spec.robustness.samples} samples, each number of an entry's search (its gains, filters and "
                f"bounds) times its own factor from U[{1 - spec.robustness.spread:g}, {1 + spec.robustness.spread:g}] "
                f"(seed {spec.robustness.seed}; a name gets the same factor in every entry), flown on "
                f"{', '.join(spec.robustness.cases)}.", ""]
        out += F.robustness_sentences(rob, titles) + [""]
        out += ["| aircraft | entry | bounds met | `tracking` | worst RMS 3-D [m] | worst max 3-D [m] |",
                "|---|---|---|---|---|---|"]
        for rr in sorted(rob, key=lambda x: (x.aircraft, -x.pass_rate, x.worst_rms_m)):
            out.append(f"| {rr.aircraft} | {titles[rr.entry]} | {rr.passed}/{rr.runs} | {rr.tracking}/{rr.runs} | "
                       f"{_fmt(rr.worst_rms_m)} | {_fmt(rr.worst_max_m)} |")
        out.append("")
    sen = F.sensing(rows)
    if sen:
        out += ["## Sensing: own-position noise", "",
                f"`navigation.position_noise_m` at {', '.join(f'{v:g}' for v in spec.sensing.levels_m)} m, seeds "
                f"{', '.join(map(str, spec.sensing.seeds))}, on {', '.join(spec.sensing.cases)}; the ratio is to the "
                f"same entry's noiseless rows of the same cases.", ""]
        out += F.sensing_sentences(sen, titles) + [""]
        out += ["| aircraft | noise [m] | entry | geo. mean RMS 3-D [m] | x noiseless | bounds met |",
                "|---|---|---|---|---|---|"]
        for s in sorted(sen, key=lambda s: (s.aircraft, s.level_m, s.score_m)):
            out.append(f"| {s.aircraft} | {s.level_m:g} | {titles[s.entry]} | {_fmt(s.score_m)} | "
                       f"{_fmt(s.ratio_to_nominal)} | {s.passed}/{s.runs} |")
        out.append("")
    n_train = len(suite.train)
    out += ["## Budget: equal by construction", "",
            f"Every tuned entry had the suite's one budget: {budget.trials} trials of `aapf-tune`'s machinery "
            f"({budget.sampler.type} sampler seed {budget.sampler.seed}, {budget.sampler.startup_trials} random "
            f"start-up trials; {budget.pruner.type} pruner), the objective `{budget.objective.metric}` mean + "
            f"{budget.objective.worst_weight:g} x worst over the same {n_train} training flights "
            f"({len(spec.training.cases)} cases on each of {len(spec.aircraft)} aircraft), one gain set per entry for "
            f"every aircraft. The suite file has no per-entry budget key; fixed gains enter only as "
            f"`untuned`.", "",
            "| entry | controller | information | trials | training objective | start |", "|---|---|---|---|---|---|"]
    for e in suite.entries:
        t = tuned.get(e.name)
        if t is None:
            out.append(f"| {e.title} | {e.controller['type']} | {e.information} | 0 (untuned: {e.untuned}) | | "
                       f"{e.training_note or 'its own gains'} |")
        else:
            start = e.start_note or (f"tuning `{e.tuning}`" if e.tuning else "the suite's start")
            if t["best_trial"] == 0:
                start += "; kept: no trial beat it"
            out.append(f"| {e.title} | {e.controller['type']} | {e.information} | {t['finished']} | "
                       f"{t['objective']:.4g} (trial {t['best_trial']}) | {start} |")
    out += ["", "The training objective is a training figure, shown for the budget's sake; no figure of the "
            "`train` rows of `leaderboard.csv` is a result.", "",
            "The race's wall and CPU time, its workers and the machine are in `cost.json`, the one output that "
            "differs between two runs of the race.", ""]
    return "\n".join(out)


def _bounds_text(b: Mapping[str, float]) -> str:
    return ", ".join(f"`{k}` <= {v:g}" for k, v in b.items()) or "none"


def _family_bounds(b: Mapping[str, Mapping[str, float]]) -> str:
    return "; ".join(f"{fam}: {_bounds_text(v)}" for fam, v in b.items()) or "none"


def _capture_table(suite: Suite, cap: Sequence[F.LeaderRow], titles: Mapping[str, str]) -> list[str]:
    cases = sorted({(r.family, r.case) for r in cap})
    out = ["## Capture: time to come inside 5 m for good [s]", "",
           "`capture_time_s` of each capture case (docs/metrics.md); n/a: never captured.", ""]
    for ac in suite.spec.aircraft:
        out += [f"### {ac}", "", "| entry | " + " | ".join(c for _, c in cases) + " |",
                "|---|" + "---|" * len(cases)]
        for e in suite.entries:
            by = {(r.family, r.case): r for r in cap if r.entry == e.name and r.aircraft == ac}
            out.append(f"| {titles[e.name]} | " + " | ".join(
                _fmt(by[c].capture_time_s) + (f" ({by[c].regime})" if by[c].regime != "tracking" else "")
                if c in by else "" for c in cases) + " |")
        out.append("")
    return out


ENTRY_HEAD = "# Written by aapf-bench: "


def entry_yaml(suite: Suite, name: str, controller: Mapping[str, Any], t: Mapping[str, Any] | None) -> str:
    """What an entry flew, as a scenario for aapf-run: the first test case on the first
    aircraft with the entry's controller (``--set aircraft=...`` for another)."""
    import yaml

    from harness.config import scenario_from_dict

    e = suite.entry(name)
    case = suite.test[0]
    raw = {**case.raw, "controller": dict(controller)}
    raw["name"] = f"{suite.name}_{name}"
    raw["description"] = f"{e.title}: what it flew in the race {suite.name}"
    scenario_from_dict(raw)
    how = (f"untuned: {e.untuned}" if t is None else
           f"tuned: {t['finished']} trials, best trial {t['best_trial']}, training objective {t['objective']:.6g}")
    head = (f"{ENTRY_HEAD}{suite.path.name}, entry {name!r} ({how}).\n"
            f"# Its controller block is what the race flew on every aircraft; the scenario is the first test case\n"
            f"# ({case.family}/{case.label}) on {case.aircraft}. Run it: aapf-run THIS_FILE [--set aircraft=...]\n")
    return head + yaml.safe_dump(raw, sort_keys=False, default_flow_style=None, width=110)


def write_outputs(suite: Suite, out: Path, runs: Sequence[BenchRun], rows: Mapping[str, Mapping[str, str]],
                  controllers: Mapping[str, Mapping[str, Any]], tuned: Mapping[str, Mapping[str, Any]],
                  wall_s: float, cpu_s: float, workers: int) -> dict[str, Path]:
    from harness.outputs.owned import write_text

    lrows = leader_rows(suite, runs, rows, tuned)
    paths = {"csv": out / "leaderboard.csv", "md": out / "leaderboard.md", "cost": out / "cost.json"}
    write_text(paths["csv"], csv_text(lrows))
    write_text(paths["md"], markdown(suite, lrows, controllers, tuned))
    (out / "entries").mkdir(exist_ok=True)
    for e in suite.entries:
        p = out / "entries" / f"{e.name}.yaml"
        write_text(p, entry_yaml(suite, e.name, controllers[e.name], tuned.get(e.name)))
        paths[f"entry {e.name}"] = p
    write_text(paths["cost"], cost_text(paths["cost"], wall_s, cpu_s, workers, len(runs),
                                        sum(int(t["finished"]) for t in tuned.values())))
    return paths


def cost_text(path: Path, wall_s: float, cpu_s: float, workers: int, runs: int, trials: int) -> str:
    """``cost.json``: this call appended to the earlier calls of the same race (a resumed race
    costs the sum of its calls; the first call of a race from an empty folder is its whole
    cost), with the machine."""
    calls: list[dict[str, Any]] = []
    try:
        old = json.loads(path.read_text(encoding="utf-8"))
        if isinstance(old, dict) and isinstance(old.get("calls"), list):
            calls = [c for c in old["calls"] if isinstance(c, dict)]
    except (OSError, ValueError):
        pass
    calls.append({"wall_s": round(wall_s, 1), "cpu_s": round(cpu_s, 1), "workers": workers})
    cost = {"total_wall_s": round(sum(float(c.get("wall_s", 0)) for c in calls), 1),
            "total_cpu_s": round(sum(float(c.get("cpu_s", 0)) for c in calls), 1),
            "runs": runs, "tune_trials": trials, "calls": calls, "cpus": os.cpu_count(),
            "machine": platform.machine(), "processor": _processor(), "python": platform.python_version()}
    return json.dumps(cost, indent=2) + "\n"


def _processor() -> str:
    """The CPU's model name (Linux), else what platform knows."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()
