"""Same results before and after a change that should not change any: five jobs, one per kind, run in a
baseline commit and in this checkout, and every result file of their manifests compared by SHA-256.

    python bench/same_results.py [--baseline REV] [--markdown FILE]

The jobs: the thesis' Case 1 (``python run.py``), the ground job (``experiment=groundrisk_daejeon``), a
ship scenario (``scenario=ship_head_on``), a traffic run (300 aircraft, 120 s) and a safety batch (200
encounters).  Each runs from an empty stage cache of its own (numba's cache is shared: a compiled kernel
is the same machine code either way).  The baseline is checked out with ``git worktree`` into a temporary
folder, removed afterwards.  The stage cache keys are not compared: they fingerprint the code, which
changed.  Exit status 1 when any file differs, so a refactoring that moves a result fails here.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.checkout import checkout  # noqa: E402

JOBS = {
    "air: thesis Case 1": [],
    "ground: Daejeon": ["experiment=groundrisk_daejeon"],
    "sea: ship_head_on": ["scenario=ship_head_on"],
    "traffic: 300 aircraft, 120 s": ["scenario=traffic", "scenario.n_aircraft=300", "scenario.duration_s=120"],
    "safety: 200 encounters": ["scenario=safety_uncor", "scenario.n_encounters=200"],
}


def run_job(checkout: Path, work: Path, overrides: list[str]) -> tuple[float, dict[str, str]]:
    """Run ``run.py overrides`` in ``checkout`` with a stage cache of its own; the wall clock and the
    manifest's ``{file: sha256}``."""
    run_dir = work / "run"
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(work / "stages"), "MPLBACKEND": "Agg"}
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, str(checkout / "run.py"), f"hydra.run.dir={run_dir}", *overrides],
        cwd=checkout,
        env=env,
        capture_output=True,
        text=True,
    )
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"error: {checkout}: run.py {' '.join(overrides)} failed: {done.stderr.strip()[-600:]}")
    return wall, json.loads((run_dir / "manifest.json").read_text())["files"]


def compare(base: dict[str, str], this: dict[str, str]) -> list[str]:
    """The files that differ: missing on one side, or another SHA-256."""
    return sorted(k for k in base.keys() | this.keys() if base.get(k) != this.get(k))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", default="HEAD", help="the commit to compare with (default: HEAD)")
    ap.add_argument("--markdown", type=Path, help="also write the table to this file")
    args = ap.parse_args(argv)
    lines = [
        f"| job | files | baseline {args.baseline} s | this checkout s | files that differ |",
        "|---|---|---|---|---|",
    ]
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        with checkout(ROOT, args.baseline, Path(tmp) / "baseline") as base:
            for k, (label, overrides) in enumerate(JOBS.items()):
                t_base, f_base = run_job(base, Path(tmp) / f"b{k}", overrides)
                t_this, f_this = run_job(ROOT, Path(tmp) / f"t{k}", overrides)
                diff = compare(f_base, f_this)
                bad += bool(diff)
                shown = "none" if not diff else ", ".join(diff[:5]) + (" ..." if len(diff) > 5 else "")
                lines.append(f"| {label} | {len(f_base)} | {t_base:.1f} | {t_this:.1f} | {shown} |")
                print(lines[-1], file=sys.stderr)
    print("\n".join(lines))
    if args.markdown:
        args.markdown.write_text("\n".join(lines) + "\n")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
