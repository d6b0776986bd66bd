"""Benchmark: DAA safety over the uncorrelated encounter model (scenario=safety_uncor).

Rows:

* sampler -- 10^6 initial states from the initial network (``models.air.safety.encounter_model``);
  baseline, same run: the same network sampled one state at a time in Python (``--baseline-n``
  states, scaled to 10^6); target <= 5 s;
* batch -- one job of ``scenario=safety_uncor`` (draw, pair, both flights, outcomes, tables), cold
  (no stage cache), each size in its own process so its peak memory is its own; baseline, same
  run: the mitigated flights flown one encounter at a time (``--baseline-encounters``, scaled);
  target 10^4 encounters <= 180 s;
* study metrics -- ``stages.safety.metrics.safety_metrics`` over 10^6 synthetic encounters with
  2,000 bootstrap resamples, in its own process; target peak RSS <= 2 GiB (the documented 10^6
  SLURM study);
* sweep (``--full``) -- ``python run.py -m experiment=safety_uncor`` with 10 batches of 10^4
  encounters under the joblib launcher (2 workers), cold, with the default pilot (DEGAS's operator
  model); baseline, same run: the same sweep with ``solver=pilot_bands`` (the fixed-delay pilot, on
  the same encounters); target 10^5 encounters <= 360 s; the risk ratio (its induced part) and the
  LoWC ratio with their 95 % intervals.

    python bench/safety.py [--sizes 1000 10000] [--full] [--json FILE] [--markdown FILE]

``--markdown`` writes the table as the page that docs/results/safety.md includes.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def _sampler(n: int, baseline_n: int) -> list[dict]:
    import numpy as np

    from encounter_models import UNCOR_1200
    from formats.encounter_model import read_model
    from models.air.safety import encounter_model as em

    model = read_model(UNCOR_1200)
    t0 = time.perf_counter()
    bins = em.sample_initial(model, n, np.random.default_rng(0))
    em.values_of(model, bins, np.random.default_rng(1))
    fast = time.perf_counter() - t0
    rng = np.random.default_rng(2)
    net = model.initial
    order = net.order()
    t0 = time.perf_counter()
    for _ in range(baseline_n):  # one state at a time: each variable from its parents' column
        x = np.zeros((1, len(net.bins)), dtype=np.int64)
        for i in order:
            c = net.counts[i][:, net.column(i, x)[0]]
            x[0, i] = rng.choice(len(c), p=c / c.sum())
    slow = (time.perf_counter() - t0) * n / baseline_n
    return [
        {
            "row": "sampler",
            "size": n,
            "seconds": fast,
            "baseline_seconds": slow,
            "speedup": slow / fast,
            "target_s": 5.0 if n == 1_000_000 else None,
            "met": fast <= 5.0 if n == 1_000_000 else None,
            "peak_rss_mib": None,
            "note": f"baseline: one state at a time ({baseline_n} states, scaled)",
        }
    ]


def _batch_child(n: int, baseline: int) -> None:
    """One cold batch in this process; prints a JSON line."""
    import numpy as np

    from pipeline import app
    from pipeline import run as pipeline_run
    from pipeline.compose import compose_raw
    from stages.safety import chain, simulate

    with tempfile.TemporaryDirectory() as tmp:
        cfg = app.to_schema(compose_raw(["scenario=safety_uncor", f"scenario.n_encounters={n}", "plot.enabled=false"]))
        import dataclasses

        cfg = dataclasses.replace(cfg, cache=dataclasses.replace(cfg.cache, enabled=False))
        t0 = time.perf_counter()
        pipeline_run.run(cfg, Path(tmp) / "run")
        seconds = time.perf_counter() - t0
        slow = None
        if baseline:
            from config.resolvers import models as resolver_models
            from config.safety import models as safety_models
            from formats.encounter_model import read_model
            from models.air.resolution.resolvers import BandsResolver
            from models.air.safety import flights as ef
            from models.air.safety import pairing as ep

            prm = chain.batch_params(cfg)
            enc = simulate.encounters(
                read_model(safety_models.intruder_source(cfg.scenario).path), prm, np.random.default_rng(5)
            ).enc
            resolver = BandsResolver("b", resolver_models.bands_params_of(cfg.solver.bands), 1)
            pilot, alerter = safety_models.pilot_of(cfg.solver), chain.alerter(cfg)

            def fly(e):
                return ef.fly_mitigated(
                    e, resolver, pilot, prm.limits, alerter, np.random.default_rng(0), own_limits=prm.own_limits
                )

            fly(ep.subset(enc, [0]))  # compiled before timing
            t0 = time.perf_counter()
            for e in range(baseline):
                fly(ep.subset(enc, [e]))
            t1 = time.perf_counter()
            fly(enc)
            lockstep = time.perf_counter() - t1
            slow = (t1 - t0) * n / baseline - lockstep + seconds  # the batch with one-at-a-time flights
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps({"seconds": seconds, "baseline_seconds": slow, "peak_rss_mib": rss}))


def _study_child(n: int) -> None:
    """The study's metrics over ``n`` synthetic encounters in this process; prints a JSON line."""
    import numpy as np
    import pandas as pd

    from stages.safety import metrics

    rng = np.random.default_rng(0)
    frame = pd.DataFrame(
        {
            "weight": rng.exponential(1.0, n),
            "nmac_unmitigated": rng.random(n) < 0.01,
            "nmac_mitigated": rng.random(n) < 0.001,
            "lowc_unmitigated": rng.random(n) < 0.2,
            "lowc_mitigated": rng.random(n) < 0.07,
        }
    )
    t0 = time.perf_counter()
    metrics.safety_metrics(frame, 2000, 0, metrics.event_labels(500, 100))
    seconds = time.perf_counter() - t0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps({"seconds": seconds, "peak_rss_mib": rss}))


def _study(n: int) -> dict:
    out = subprocess.run([sys.executable, __file__, "--study-child", str(n)], capture_output=True, text=True, cwd=ROOT)
    if out.returncode:
        raise SystemExit(out.stderr[-2000:])
    r = json.loads(out.stdout.strip().splitlines()[-1])
    return {
        "row": "study metrics",
        "size": n,
        "seconds": r["seconds"],
        "baseline_seconds": None,
        "speedup": None,
        "target_s": None,
        "met": r["peak_rss_mib"] <= 2048,
        "peak_rss_mib": r["peak_rss_mib"],
        "note": "safety_metrics, 2000 bootstrap resamples, synthetic encounters; target peak RSS <= 2048 MiB",
    }


def _batch(n: int, baseline: int) -> dict:
    out = subprocess.run(
        [sys.executable, __file__, "--child", str(n), str(baseline)], capture_output=True, text=True, cwd=ROOT
    )
    if out.returncode:
        raise SystemExit(out.stderr[-2000:])
    r = json.loads(out.stdout.strip().splitlines()[-1])
    return {
        "row": "batch",
        "size": n,
        "seconds": r["seconds"],
        "baseline_seconds": r["baseline_seconds"],
        "speedup": r["baseline_seconds"] / r["seconds"] if r["baseline_seconds"] else None,
        "target_s": 180.0 if n == 10_000 else None,
        "met": (r["seconds"] <= 180.0) if n == 10_000 else None,
        "peak_rss_mib": r["peak_rss_mib"],
        "note": f"baseline: mitigated flights one encounter at a time ({baseline} flown, scaled)" if baseline else "",
    }


def _sweep(solver: str, baseline_s: float | None = None) -> dict:
    import pandas as pd

    with tempfile.TemporaryDirectory() as tmp:
        sweep = Path(tmp) / "sweep"
        cmd = [
            sys.executable,
            str(ROOT / "run.py"),
            "-m",
            "experiment=safety_uncor",
            f"solver={solver}",
            "scenario.n_encounters=10000",
            "scenario.n_batches=10",
            "hydra/launcher=joblib",
            "hydra.launcher.n_jobs=2",
            f"hydra.sweep.dir={sweep}",
        ]
        t0 = time.perf_counter()
        out = subprocess.run(
            cmd, capture_output=True, text=True, cwd=tmp, env={**os.environ, "PIPELINE_CACHE_DIR": f"{tmp}/cache"}
        )
        seconds = time.perf_counter() - t0
        if out.returncode:
            raise SystemExit(out.stderr[-2000:])
        m = pd.read_csv(sweep / "safety_metrics.csv").set_index("metric")
    rr, ind, lw = m.loc["nmac"], m.loc["nmac_induced"], m.loc["lowc"]
    return {
        "row": f"sweep solver={solver}",
        "size": 100_000,
        "seconds": seconds,
        "baseline_seconds": baseline_s,
        "speedup": baseline_s / seconds if baseline_s else None,
        "target_s": 360.0,
        "met": seconds <= 360.0,
        "peak_rss_mib": None,
        "note": f"10 batches x 10^4, joblib 2 workers, cold; risk ratio {rr.ratio:.4f} "
        f"[{rr.ratio_ci_low:.4f}, {rr.ratio_ci_high:.4f}] (induced {ind.ratio:.4f}), LoWC ratio {lw.ratio:.3f} "
        f"[{lw.ratio_ci_low:.3f}, {lw.ratio_ci_high:.3f}]"
        + (", baseline: solver=pilot_bands (the fixed-delay pilot) on the same encounters" if baseline_s else ""),
    }


def _markdown(rows: list[dict], machine: str) -> str:
    head = "| row | size | seconds | baseline s | speed-up | target s | met | peak RSS MiB | note |\n"
    head += "|---|---:|---:|---:|---:|---:|---|---:|---|\n"
    fmt = lambda v, f: "" if v is None else format(v, f)  # noqa: E731
    body = "".join(
        f"| {r['row']} | {r['size']:,} | {r['seconds']:.2f} | {fmt(r['baseline_seconds'], '.1f')} | "
        f"{fmt(r['speedup'], '.1f')} | {fmt(r['target_s'], '.0f')} | {'' if r['met'] is None else r['met']} | "
        f"{fmt(r['peak_rss_mib'], '.0f')} | {r['note']} |\n"
        for r in rows
    )
    return f"Written by `python bench/safety.py --markdown ...` on {machine}.\n\n{head}{body}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    ap.add_argument("--sampler-n", type=int, default=1_000_000)
    ap.add_argument("--baseline-n", type=int, default=5000)
    ap.add_argument("--baseline-encounters", type=int, default=40)
    ap.add_argument("--full", action="store_true", help="also the 10^5-encounter sweep (about 10 min)")
    ap.add_argument("--json")
    ap.add_argument("--markdown")
    ap.add_argument("--child", nargs=2, type=int, help=argparse.SUPPRESS)
    ap.add_argument("--study-child", type=int, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        _batch_child(*a.child)
        return 0
    if a.study_child:
        _study_child(a.study_child)
        return 0
    import os
    import platform

    machine = f"{platform.processor() or platform.machine()}, {len(os.sched_getaffinity(0))} CPUs"
    rows = _sampler(a.sampler_n, a.baseline_n)
    for n in a.sizes:
        rows.append(_batch(n, a.baseline_encounters if n == max(a.sizes) else 0))
    rows.append(_study(1_000_000))
    if a.full:
        base = _sweep("pilot_bands")
        rows += [_sweep("pilot_degas", base["seconds"]), base]
    table = _markdown(rows, machine)
    print(table)
    if a.json:
        Path(a.json).write_text(json.dumps({"machine": machine, "rows": rows}, indent=1) + "\n")
    if a.markdown:
        Path(a.markdown).write_text(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
