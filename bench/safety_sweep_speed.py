"""Benchmark: the safety sweep's wall time against an earlier commit, measured in the same run.

``python run.py -m experiment=safety_uncor`` with ``--batches`` batches of ``--n`` encounters under the
joblib launcher (2 workers, no stage cache) in this tree and in a git worktree of ``--baseline``;
each tree's numba kernels compiled first by a small job of its own (its own numba cache folder), so
that both are timed warm.  The same jobs' encounter files are compared byte for byte.  The 10^6 row
is the measured sweep scaled by its batch count (batches are independent and of one size: each is
a job of its own, and the sweep's memory is that of its two workers' batches).

    python bench/safety_sweep_speed.py --baseline REV [--n 10000] [--batches 10] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.checkout import checkout  # noqa: E402
from bench.safety_defaults import emit  # noqa: E402


def _sweep(tree: Path, tmp: Path, n: int, batches: int) -> tuple[float, Path]:
    env = {
        **os.environ,
        "PIPELINE_CACHE_DIR": str(tmp / "cache"),
        "NUMBA_CACHE_DIR": str(tmp / "numba"),
        "PYTHONPATH": str(tree),
    }
    warm = [sys.executable, str(tree / "run.py"), "scenario=safety_uncor", "scenario.n_encounters=50"]
    subprocess.run(warm + [f"hydra.run.dir={tmp / 'warm'}"], cwd=tmp, env=env, check=True, capture_output=True)
    sweep = tmp / "sweep"
    cmd = [
        sys.executable,
        str(tree / "run.py"),
        "-m",
        "experiment=safety_uncor",
        f"scenario.n_encounters={n}",
        f"scenario.n_batches={batches}",
        "hydra/launcher=joblib",
        "hydra.launcher.n_jobs=2",
        "cache.enabled=false",
        f"hydra.sweep.dir={sweep}",
    ]
    t0 = time.perf_counter()
    out = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if out.returncode:
        raise SystemExit(out.stderr[-2000:])
    return seconds, sweep


def main(argv=None) -> int:
    import pandas as pd

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", required=True, help="the commit to measure against (e.g. the one before the work)")
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--batches", type=int, default=10)
    ap.add_argument("--markdown")
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        (tmp / "head").mkdir()
        ours, ours_dir = _sweep(ROOT, tmp / "head", a.n, a.batches)
        rss_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        with checkout(ROOT, a.baseline, tmp / "tree") as tree:
            (tmp / "base").mkdir()
            theirs, theirs_dir = _sweep(tree, tmp / "base", a.n, a.batches)
        jobs = sorted(p.name for p in ours_dir.iterdir() if (p / "results" / "encounters.parquet").is_file())
        same = sum(
            (ours_dir / j / "results" / "encounters.parquet").read_bytes()
            == (theirs_dir / j / "results" / "encounters.parquet").read_bytes()
            for j in jobs
        )
    total = a.n * a.batches
    rows = [
        {
            "row": f"sweep, {a.batches} batches x {a.n:,}",
            "encounters": f"{total:,}",
            "seconds": f"{ours:.1f}",
            f"baseline {a.baseline} s": f"{theirs:.1f}",
            "speed-up": f"{theirs / ours:.2f}",
            "goal s": "120" if total == 100_000 else "",
            "met": str(ours <= 120) if total == 100_000 else "",
            "peak RSS of a worker MiB": f"{rss_mib:.0f}",
            "encounter files identical": f"{same} of {len(jobs)}",
        },
        {
            "row": "10^6, projected (batches x 10)",
            "encounters": f"{total * 1_000_000 // total:,}",
            "seconds": f"{ours * 1_000_000 / total:.0f}",
            f"baseline {a.baseline} s": f"{theirs * 1_000_000 / total:.0f}",
            "speed-up": f"{theirs / ours:.2f}",
            "goal s": "1200",
            "met": str(ours * 1_000_000 / total <= 1200),
            "peak RSS of a worker MiB": f"{rss_mib:.0f}",
            "encounter files identical": "",
        },
    ]
    text = (
        f"Written by `python bench/safety_sweep_speed.py --baseline {a.baseline} --n {a.n} --batches {a.batches}` "
        f"on {os.uname().machine}, {os.cpu_count()} CPUs (joblib, 2 workers, warm numba caches, no stage cache; "
        "the baseline tree measured in the same run).\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )
    return emit(text, a.markdown)


if __name__ == "__main__":
    sys.exit(main())
