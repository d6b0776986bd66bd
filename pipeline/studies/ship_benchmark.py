"""The ship-avoidance benchmark report: one table and one figure over every job of a sweep.

    python -m pipeline.studies.ship_benchmark SWEEP_DIR
    python -m pipeline.studies.ship_benchmark SWEEP_DIR [SWEEP_DIR ...] --out DIR   # several sweeps as one benchmark

Reads each job's ``results/ship_encounter_metrics.csv`` (one row per own
ship / target pair), ``results/events.json`` (arrival, failed solves) and
``run_log.json`` (NMPC solve times), and writes ``SWEEP_DIR/ship_benchmark.csv``
and ``.md`` (overall and per encounter type: encounters, collision-free
rate, COLREGs compliance, minimum separation, path deviation, time lost; the
share of runs in which the last-resort layer took over) and
``ship_benchmark.png`` (minimum-separation histogram, compliance by type), and
``ship_benchmark_losses.csv``: every pair under the safety radius with its job's
seed and target count (to re-run it) and the PDAF track's error at the closest
approach.
An encounter is collision-free when every pair keeps the safety radius.
NMPC times: the median of the per-run medians and the 95th percentile of
the per-run p95 (per-step times are wall clock and stay in each run log).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from hydra.experimental.callback import Callback

from reports import io


def collect(sweep: Path):
    pairs, runs = [], []
    for job in sorted(p for p in sweep.iterdir() if p.is_dir() and (p / "manifest.json").is_file()):
        m = pd.read_csv(job / "results" / "ship_encounter_metrics.csv")
        ev = json.loads((job / "results" / "events.json").read_text())
        log = json.loads((job / "run_log.json").read_text()).get("timings", {}).get("nmpc_solve_ms", {})
        n_targets = len(m)
        seed = _seed(job)
        m = m.assign(job=job.name, n_targets=n_targets, seed=seed)
        pairs.append(m)
        runs.append(
            {
                "job": job.name,
                "n_targets": n_targets,
                "collision_free": bool(not m.collision.any()),
                "min_distance_m": float(m.min_distance_m.min()),
                "arrived": bool(np.isfinite(ev["arrived_t"])),
                "failed_solves": int(ev["nmpc_failed_solves"]),
                "nmpc_median_ms": log.get("median", np.nan),
                "last_resort": any(e["kind"] == "emergency" for e in ev["events"]),
                "nmpc_p95_ms": log.get("p95", np.nan),
            }
        )
    failed = [p.name for p in sweep.iterdir() if p.is_dir() and (p / "traceback.txt").is_file()]
    return (pd.concat(pairs, ignore_index=True) if pairs else pd.DataFrame()), pd.DataFrame(runs), failed


def _seed(job: Path):
    """The job's scenario.seed, from its resolved config (None when absent)."""
    import yaml  # lazy: start-up (yaml about 0.05 s to import), only this path needs it

    path = job / "config_resolved.yaml"
    if not path.is_file():
        return None
    sc = (yaml.safe_load(path.read_text()) or {}).get("scenario") or {}
    return sc.get("seed")


def losses(pairs: pd.DataFrame) -> pd.DataFrame:
    """Pairs under the safety radius, closest first: where to look, and whether the track was off."""
    cols = [
        c
        for c in (
            "job",
            "seed",
            "n_targets",
            "encounter",
            "min_distance_m",
            "track_error_at_cpa_m",
            "colregs_compliant",
        )
        if c in pairs.columns
    ]
    return pairs[pairs.collision][cols].sort_values("min_distance_m").reset_index(drop=True)


def summary(pairs: pd.DataFrame, runs: pd.DataFrame, failed) -> pd.DataFrame:
    pairs = pairs.assign(type=pairs.encounter.str.split(": ").str[-1])
    rows = [
        {
            "group": "all encounters",
            "encounters": len(runs),
            "collision_free_pct": 100 * runs.collision_free.mean(),
            "goal_reached_pct": 100 * runs.arrived.mean(),
            "min_separation_p5_m": float(np.percentile(runs.min_distance_m, 5)),
            "min_separation_median_m": float(runs.min_distance_m.median()),
            "colregs_compliant_pct": 100 * pairs.colregs_compliant.mean(),
            "path_deviation_median_m": float(pairs.path_deviation_m.median()),
            "time_lost_median_s": float(pairs.time_lost_s.median()),
            "time_lost_min_s": float(pairs.time_lost_s.min()),
            "nmpc_median_ms": float(runs.nmpc_median_ms.median()),
            "nmpc_p95_ms": float(np.percentile(runs.nmpc_p95_ms, 95)),
            "failed_solves": int(runs.failed_solves.sum()),
            "failed_runs": len(failed),
            "last_resort_pct": 100 * runs.last_resort.mean(),
        }
    ]
    for n, g in runs.groupby("n_targets"):
        rows.append(
            {
                "group": f"{n} target{'s' if n > 1 else ''}",
                "encounters": len(g),
                "collision_free_pct": 100 * g.collision_free.mean(),
                "goal_reached_pct": 100 * g.arrived.mean(),
                "min_separation_p5_m": float(np.percentile(g.min_distance_m, 5)),
                "min_separation_median_m": float(g.min_distance_m.median()),
            }
        )
    for t, g in pairs.groupby("type"):
        rows.append(
            {
                "group": f"pair: {t}",
                "encounters": len(g),
                "collision_free_pct": 100 * (~g.collision).mean(),
                "min_separation_p5_m": float(np.percentile(g.min_distance_m, 5)),
                "min_separation_median_m": float(g.min_distance_m.median()),
                "colregs_compliant_pct": 100 * g.colregs_compliant.mean(),
                "path_deviation_median_m": float(g.path_deviation_m.median()),
                "time_lost_median_s": float(g.time_lost_s.median()),
            }
        )
    return pd.DataFrame(rows)


def figure(pairs, runs, table, path: Path, dpi=120) -> Path:
    import matplotlib  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.6))
    safety = float(pairs.safety_radius_m.iloc[0]) if len(pairs) else 15.0
    a.hist(runs.min_distance_m, bins=np.arange(0, max(60.0, runs.min_distance_m.max() + 2.5), 2.5), color="#3182bd")
    a.axvline(safety, color="#d7301f", ls="--", label=f"safety radius {safety:g} m")
    a.set_xlabel("closest approach of an encounter (all targets) [m]")
    a.set_ylabel("encounters")
    a.set_title(f"Minimum separation, {len(runs)} encounters")
    a.legend(fontsize=8)
    per = table[table.group.str.startswith("pair: ")]
    y = np.arange(len(per))
    b.barh(y - 0.2, per.collision_free_pct, 0.4, color="#31a354", label="collision-free")
    b.barh(y + 0.2, per.colregs_compliant_pct, 0.4, color="#756bb1", label="COLREGs-compliant")
    b.set_yticks(y, [f"{g[6:]} ({n})" for g, n in zip(per.group, per.encounters)], fontsize=8)
    b.set_xlim(0, 100)
    b.set_xlabel("pairs [%]")
    b.set_title("By encounter type (pairs)")
    b.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    fig.suptitle("Ship avoidance benchmark (scenario=ship_random)")
    fig.tight_layout()
    return io.save_figure(path, fig, dpi)


def collect_all(sweeps) -> tuple:
    """``collect`` over several sweeps (e.g. seed ranges run apart); a job is named SWEEP/JOB."""
    if len(sweeps) == 1:
        return collect(sweeps[0])
    parts = [collect(s) for s in sweeps]
    name = lambda s, frame: frame.assign(job=s.name + "/" + frame.job) if not frame.empty else frame  # noqa: E731
    pairs = pd.concat([name(s, p) for s, (p, _, _) in zip(sweeps, parts)], ignore_index=True)
    runs = pd.concat([name(s, r) for s, (_, r, _) in zip(sweeps, parts)], ignore_index=True)
    return pairs, runs, [f"{s.name}/{f}" for s, (_, _, fl) in zip(sweeps, parts) for f in fl]


def report(sweep: Path, *more: Path, out: Path = None) -> Path:
    """The report of one sweep (written into it) or of several together (written to ``out``)."""
    sweeps = [sweep, *more]
    out = Path(out) if out is not None else sweep
    pairs, runs, failed = collect_all(sweeps)
    if runs.empty:
        raise SystemExit(f"error: {', '.join(map(str, sweeps))}: no finished ship_random runs")
    out.mkdir(parents=True, exist_ok=True)
    sweep = out
    table = summary(pairs, runs, failed)
    io.write_csv(sweep / "ship_benchmark_pairs.csv", pairs)
    io.write_csv(sweep / "ship_benchmark.csv", table)
    io.write_csv(sweep / "ship_benchmark_losses.csv", losses(pairs))
    shown = table.round(1).astype(object).where(table.notna(), "–")  # "–": does not apply to the group
    io.write_text(sweep / "ship_benchmark.md", shown.to_markdown(index=False, floatfmt=".1f") + "\n")
    figure(pairs, runs, table, sweep / "ship_benchmark.png")
    return sweep / "ship_benchmark.csv"


class BenchmarkReport(Callback):
    """Hydra callback of ``experiment=ship_benchmark``: the report at the end of the multirun."""

    def on_multirun_end(self, config, **kwargs) -> None:
        sweep = Path(config.hydra.sweep.dir)
        if sweep.is_dir():
            print(f"benchmark: {report(sweep)}")


def main(argv=None) -> int:

    ap = argparse.ArgumentParser(
        prog="python -m pipeline.studies.ship_benchmark",
        description="the ship benchmark report of one or more finished sweeps",
    )
    ap.add_argument("sweeps", nargs="+", type=Path, help="ship_benchmark sweep folders")
    ap.add_argument("--out", type=Path, help="where the report of several sweeps goes (default: the one sweep)")
    args = ap.parse_args(sys.argv[1:] if argv is None else argv)
    missing = [str(s) for s in args.sweeps if not s.is_dir()]
    if missing:
        sys.stderr.write(f"error: not a sweep folder: {missing[0]}\n")
        return 2
    if len(args.sweeps) > 1 and args.out is None:
        sys.stderr.write("error: --out: needed with several sweeps (the folder the joint report goes to)\n")
        return 2
    print(f"benchmark: {report(*args.sweeps, out=args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
