"""Benchmark: a cost-weight sweep (5 cases x N values of cost.w_rank) through the stage cache.

Three passes over the same 5 x N jobs, in-process (pipeline.run), on this machine:

* ``no cache`` -- cache.enabled=false: every stage of every job computed (the baseline);
* ``cold``     -- one empty shared cache: the first value of each case computes the flights,
                  the others reuse simulate/detect/bands/resolve/recover and recompute score;
* ``warm``     -- the same sweep again: every stage a cache hit.

Prints, per pass, the wall time and the hit/computed counts of every stage (from each job's
``run_log.json``), and the ratio to the baseline.

    python bench/sweep_cache.py [--values 10] [--plots] [--no-baseline]
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

CASES = ["case1_head_on", "case2_acute", "case3_obtuse", "case4_climb", "case5_descent"]


def sweep(out: Path, values, plots: bool, cache_on: bool):
    from pipeline import run as pipeline_run
    from pipeline.compose import project_config

    counts: dict[str, Counter] = {}
    t0 = time.perf_counter()
    for name in CASES:
        for w in values:
            cfg = project_config(
                [
                    f"scenario={name}",
                    "solver=daidalus_bands",
                    f"cost.w_rank={w}",
                    f"plot.enabled={str(plots).lower()}",
                    f"cache.enabled={str(cache_on).lower()}",
                ]
            )
            run_dir = out / f"{name}_w{w}"
            pipeline_run.run(cfg, run_dir)
            for s in json.loads((run_dir / "run_log.json").read_text())["stages"]:
                counts.setdefault(s["stage"], Counter())[s["cache"]] += 1
    return time.perf_counter() - t0, counts


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--values", type=int, default=10, help="number of cost.w_rank values (default 10)")
    ap.add_argument("--plots", action="store_true", help="render the figures too")
    ap.add_argument("--no-baseline", action="store_true", help="skip the cache-disabled pass")
    args = ap.parse_args(argv)
    logging.disable(logging.INFO)
    values = [round(0.05 * (k + 1), 4) for k in range(args.values)]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        os.environ["PIPELINE_CACHE_DIR"] = str(tmp / "cache")
        if not args.no_baseline:
            rows.append(("no cache", *sweep(tmp / "nocache", values, args.plots, False)))
        rows.append(("cold", *sweep(tmp / "cold", values, args.plots, True)))
        rows.append(("warm", *sweep(tmp / "warm", values, args.plots, True)))
    base = rows[0][1] if not args.no_baseline else None
    jobs = len(CASES) * len(values)
    print(
        f"sweep: {len(CASES)} cases x {len(values)} values of cost.w_rank = {jobs} jobs, "
        f"plots {'on' if args.plots else 'off'}, in-process, {os.cpu_count()} cores"
    )
    stages = list(rows[-1][2])
    print(f"{'pass':<9} {'wall s':>8} {'s/job':>7} {'vs no cache':>12}  " + "  ".join(f"{s} hit/comp" for s in stages))
    for name, wall, counts in rows:
        ratio = f"{base / wall:.1f}x" if base else "-"
        cells = "  ".join(
            f"{counts.get(s, Counter())['hit']:>3}/{counts.get(s, Counter())['computed']:<3}".rjust(len(s) + 9)
            for s in stages
        )
        print(f"{name:<9} {wall:>8.2f} {wall / jobs:>7.3f} {ratio:>12}  {cells}")


if __name__ == "__main__":
    main()
