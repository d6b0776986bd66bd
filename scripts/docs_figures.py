"""The figures the results pages show, from the one multirun that regenerates the documents.

    python scripts/docs_figures.py [--from SWEEP_DIR]

Runs ``python run.py -m experiment=paper`` into a temporary folder (or reads a finished sweep of it given
with ``--from``) and copies the figures below into ``docs/results/figures/``, where the pages include
them.  ``tests/pipeline/test_paper.py`` checks that the experiment still draws every one of them and
that the committed copies have the same size in pixels.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "results" / "figures"
# docs/results/figures/<name> <- <sweep>/<job>/figures/<name>
FIGURES = {
    "case1_head_on_bands.png": "0_thesis_case1",
    "case1_head_on_resolutions_map.png": "0_thesis_case1",
    "case1_head_on_return_offsets_wcs.png": "0_thesis_case1",
    "case4_climb_vertical_profile.png": "3_thesis_case4",
    "case1_head_on_resolution_tcas_ra.png": "5_thesis_case1_tcas2",
    "groundrisk_fig11_risk_map.png": "6_groundrisk_daejeon",
    "groundrisk_fig12_paths.png": "6_groundrisk_daejeon",
    "ship_head_on_trajectories.png": "7_ship_head_on",
    "ship_crossing_distance.png": "8_ship_crossing",
}


def source(sweep: Path, name: str) -> Path:
    return sweep / FIGURES[name] / "figures" / name


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python scripts/docs_figures.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--from", dest="sweep", help="a finished sweep of experiment=paper (default: run one now)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        sweep = Path(args.sweep) if args.sweep else Path(tmp) / "sweep"
        if not args.sweep:
            cmd = [sys.executable, str(ROOT / "run.py"), "-m", "experiment=paper", f"hydra.sweep.dir={sweep}"]
            subprocess.run(cmd, cwd=tmp, check=True)
        missing = [name for name in FIGURES if not source(sweep, name).is_file()]
        if missing:
            sys.stderr.write(f"error: {sweep}: no {', '.join(missing)}; expected a finished experiment=paper sweep\n")
            return 2
        OUT.mkdir(parents=True, exist_ok=True)
        for name in FIGURES:
            shutil.copyfile(source(sweep, name), OUT / name)
    print(f"docs figures: {len(FIGURES)} into {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
