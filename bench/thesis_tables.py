"""Benchmark: the thesis' five cases end to end (simulate, detect, bands, resolve, recover,
score, tables, figures), with a cold and then a warm stage cache.

The warm run is the baseline's complement measured in the same run: every
stage comes from the cache, so it times what a researcher waits for when
re-running a sweep after changing nothing (or only a plot).  Targets on this
2-core machine: cold <= 30 s for all five cases, warm <= 3 s.

    python bench/thesis_tables.py [--no-plots]
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

CASES = ["case1_head_on", "case2_acute", "case3_obtuse", "case4_climb", "case5_descent"]


def run_all(cache: Path, out: Path, plots: bool) -> list[float]:
    from pipeline import run as pipeline_run
    from tests.helpers import compose_config

    os.environ["PIPELINE_CACHE_DIR"] = str(cache)
    times = []
    for name in CASES:
        cfg = compose_config(f"scenario={name}", "solver=daidalus_bands", f"plot.enabled={str(plots).lower()}")
        t0 = time.perf_counter()
        pipeline_run.run(cfg, out / name)
        times.append(time.perf_counter() - t0)
    return times


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args(argv)
    import logging

    logging.disable(logging.INFO)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        cold = run_all(tmp / "cache", tmp / "cold", not args.no_plots)
        warm = run_all(tmp / "cache", tmp / "warm", not args.no_plots)
    print(f"{'case':<16} {'cold s':>8} {'warm s':>8} {'cold/warm':>10}")
    for name, c, w in zip(CASES, cold, warm):
        print(f"{name:<16} {c:>8.2f} {w:>8.2f} {c / w:>9.1f}x")
    print(f"{'total':<16} {sum(cold):>8.2f} {sum(warm):>8.2f} {sum(cold) / sum(warm):>9.1f}x")
    print(
        f"targets: cold <= 30 s ({'met' if sum(cold) <= 30 else 'NOT met'}), "
        f"warm <= 3 s ({'met' if sum(warm) <= 3 else 'NOT met'})"
    )


if __name__ == "__main__":
    main()
