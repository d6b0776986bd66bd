"""A newcomer's first run: ``python run.py`` (Case 1, two aircraft, the bands figure) with an empty numba
cache and an empty stage cache, for this checkout and for a baseline commit in the same run.

    python bench/first_run.py [--baseline REV] [--repeat 1] [--markdown FILE]

The baseline is checked out with ``git worktree`` into a temporary folder (removed afterwards); both run
from a fresh cache folder each time, so every numba kernel the job needs is compiled.  The table gives the
wall clock of the whole command, the kernels compiled (the cached specialisations numba wrote) and whether
the run wrote the same result files (the SHA-256 of every file in its manifest; the stage cache keys
differ, since they fingerprint the code).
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


def _first_run(checkout: Path, work: Path) -> tuple[float, int, dict]:
    numba_dir, run_dir = work / "numba", work / "run"
    env = {**os.environ, "NUMBA_CACHE_DIR": str(numba_dir), "PIPELINE_CACHE_DIR": str(work / "stages")}
    env["MPLBACKEND"] = "Agg"
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, str(checkout / "run.py"), f"hydra.run.dir={run_dir}"],
        cwd=checkout,
        env=env,
        capture_output=True,
        text=True,
    )
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"error: {checkout}: python run.py failed: {done.stderr.strip()[-400:]}")
    kernels = sum(1 for _ in numba_dir.rglob("*.nbc"))
    files = json.loads((run_dir / "manifest.json").read_text())["files"]
    return wall, kernels, files


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", default="e9fccff", help="the commit to compare with (default: before the cut)")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each, from an empty cache every time")
    ap.add_argument("--markdown", type=Path, help="also write the table to this file (the docs include it)")
    args = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        with checkout(ROOT, args.baseline, Path(tmp) / "baseline") as base:
            for label, tree in ((f"baseline {args.baseline}", base), ("this checkout", ROOT)):
                for k in range(args.repeat):
                    work = Path(tmp) / f"{label.split()[0]}_{k}"
                    wall, kernels, files = _first_run(tree, work)
                    rows.append((label, wall, kernels, files))
                    print(f"  {label} #{k + 1}: {wall:.1f} s, {kernels} kernels", file=sys.stderr)
    base_wall = min(w for lab, w, _, _ in rows if lab.startswith("baseline"))
    base_files = rows[0][3]
    lines = [
        "| checkout | first run, wall s | kernels compiled | vs baseline | same result files |",
        "|---|---|---|---|---|",
    ]
    for label, wall, kernels, files in rows:
        same = "yes" if files == base_files else f"no ({sum(files.get(k) != v for k, v in base_files.items())} differ)"
        lines.append(f"| {label} | {wall:.1f} | {kernels} | {wall / base_wall:.2f}x | {same} |")
    print("\n".join(lines))
    if args.markdown:
        args.markdown.write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
