"""Old against new defaults of the safety evaluation: the same study, before and after the encounter
model was flown as MIT LL defines it and the pilot became DEGAS's.

Rows, each ``python run.py -m experiment=safety_uncor`` with ``--batches`` x ``--n`` encounters
(joblib, 2 workers), every table computed by this tree's ``stages.safety.metrics`` from the
encounter files:

* the defaults of commit ``--old`` (a git worktree of it, run as it was): rates redrawn only with the
  resample probability, VMD uniform on +-1000 ft, 1 NM / 1000 ft, no start separation, the ownship
  kept in [1500, 17000] ft, the fixed-delay pilot (5 s, back 10 s after the alert);
* this tree with ``solver=pilot_bands``: the encounters as MIT LL places them, the same fixed-delay pilot;
* this tree's defaults (``solver=pilot_degas``), ``solver=pilot_degas_deterministic``, and the
  defaults against an intruder with TCAS II (``scenario/intruder_equipage=tcas2``: the whole system,
  DAA and the intruder's RAs, against the unmitigated, unequipped encounter).

    python bench/safety_defaults.py [--n 10000] [--batches 2] [--old 867a7c0] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.checkout import checkout  # noqa: E402


def _sweep(tree: Path, overrides: list[str], n: int, batches: int, tmp: Path, experiment: str = "safety_uncor"):
    import pandas as pd

    sweep = tmp / f"sweep_{len(list(tmp.iterdir()))}"
    cmd = [sys.executable, str(tree / "run.py"), "-m", f"experiment={experiment}", *overrides]
    cmd += [f"scenario.n_encounters={n}", f"scenario.n_batches={batches}", "hydra/launcher=joblib"]
    cmd += ["hydra.launcher.n_jobs=2", f"hydra.sweep.dir={sweep}"]
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp / "cache"), "PYTHONPATH": str(tree)}
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=tree, env=env)
    if out.returncode:
        raise SystemExit(out.stderr[-3000:])
    frames = [pd.read_parquet(p) for p in sorted(sweep.glob("*/results/encounters.parquet"))]
    return pd.concat(frames, ignore_index=True)


def batch_call(overrides: list[str]):
    """One in-process safety batch of the composed config: (cfg, args of ``stages.safety.simulate.run``
    up to the alerter), for benches that time the batch itself."""
    from config.resolvers import models as resolver_models
    from config.safety import models as safety_models
    from models.air.resolution.resolvers import BandsResolver
    from pipeline import app
    from pipeline.compose import compose_raw
    from stages.safety import chain

    cfg = app.to_schema(compose_raw(overrides))
    resolver = BandsResolver(name=cfg.solver.name, bands=resolver_models.bands_params_of(cfg.solver.bands), start_wcs=1)
    args = (
        safety_models.intruder_source(cfg.scenario).path,
        chain.batch_params(cfg),
        resolver,
        safety_models.pilot_of(cfg.solver),
        chain.alerter(cfg),
    )
    return cfg, args


def emit(text: str, markdown: str | None) -> int:
    """Print a bench's table and write it to ``markdown`` when given; the exit status 0."""
    print(text)
    if markdown:
        Path(markdown).write_text(text)
    return 0


def _row(label: str, frame, n_boot: int) -> dict:
    from stages.safety import metrics

    m = metrics.safety_metrics(frame, n_boot, 0, metrics.event_labels(500, 100)).set_index("metric")
    ci = lambda r: f"{m.loc[r, 'ratio']:.3f} [{m.loc[r, 'ratio_ci_low']:.3f}, {m.loc[r, 'ratio_ci_high']:.3f}]"  # noqa: E731
    return {
        "defaults": label,
        "encounters": len(frame),
        "P(NMAC) unmitigated": f"{m.loc['nmac', 'unmitigated']:.2e}",
        "risk ratio": ci("nmac"),
        "unresolved": ci("nmac_unresolved"),
        "induced": ci("nmac_induced"),
        "P(LoWC) unmitigated": f"{m.loc['lowc', 'unmitigated']:.3f}",
        "LoWC ratio": ci("lowc"),
        "Kish ESS": f"{m.loc['nmac', 'ess_all']:.0f}",
    }


def main(argv=None) -> int:
    import pandas as pd

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--batches", type=int, default=2)
    ap.add_argument("--old", default="867a7c0")
    ap.add_argument("--n-boot", type=int, default=2000)
    ap.add_argument("--markdown")
    a = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        with checkout(ROOT, a.old, tmp / "old") as old:
            rows.append(_row(f"commit {a.old} (before)", _sweep(old, [], a.n, a.batches, tmp), a.n_boot))
        for label, over in (
            ("MIT LL encounters, fixed-delay pilot (solver=pilot_bands)", ["solver=pilot_bands"]),
            ("MIT LL encounters, DEGAS pilot (default)", []),
            ("MIT LL encounters, DEGAS pilot deterministic", ["solver=pilot_degas_deterministic"]),
            ("MIT LL encounters, DEGAS pilot, TCAS II intruder", ["scenario/intruder_equipage=tcas2"]),
        ):
            rows.append(_row(label, _sweep(ROOT, over, a.n, a.batches, tmp), a.n_boot))
    table = pd.DataFrame(rows).to_markdown(index=False)
    text = f"Written by `python bench/safety_defaults.py --n {a.n} --batches {a.batches} --old {a.old}`; ratios with 95 % bootstrap intervals.\n\n{table}\n"
    return emit(text, a.markdown)


if __name__ == "__main__":
    sys.exit(main())
