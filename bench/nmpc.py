"""Benchmark: closed-loop control step time (NMPC solve + last-resort check) per ship scenario.

For every scenario the full closed loop runs twice (radar, PDAF, COLREGs, NMPC with warm
start, last-resort layer): with the shipped settings (``solver.nlp_solver``, the NLP
compiled to C, ``solver.codegen``) and, as the baseline measured in the same run, with
IPOPT on the same compiled NLP (``solver.nlp_solver=ipopt``).  The table gives the
per-step wall time (median, p95, max) of both, their ratio, how far apart the two closed
loops flew (largest own-ship position difference, m: the solvers agree to their
tolerance, not bit for bit) and the closest approach of each.  Targets on this 2-core
machine (issue: ship avoidance that generalises): median <= 10 ms, p95 <= 30 ms.  The
first compiled run of a problem also builds its library (not timed: built before the
loop starts).

    python bench/nmpc.py [--scenarios ship_head_on ship_crossing ship_overtaking] [--random 5]

``--random N``: also seeds 0..N-1 of ``scenario=ship_random`` with three targets.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from hydra import compose, initialize_config_dir  # noqa: E402

from config import experiment
from config.sea import checks as sea_checks
from config.sea import models as sea_models  # noqa: E402
from models.sea import nmpc  # noqa: E402
from stages.sea import score, simulate  # noqa: E402


def closed_loop(cfg, nlp_solver=None):
    enc = simulate.encounter_of(cfg.scenario)
    settings = sea_models.nmpc_of(cfg.vehicle, cfg.solver, len(enc.targets))
    if nlp_solver is not None:
        settings = dataclasses.replace(settings, nlp_solver=nlp_solver)
    nmpc.NMPC(sea_models.usv_of(cfg.vehicle), settings)  # builds (or finds) the compiled library before timing
    return simulate.run(
        enc,
        sea_models.usv_of(cfg.vehicle),
        settings,
        sea_models.avoidance_of(cfg.vehicle, cfg.solver),
        sea_models.radar_of(cfg.detector),
        cfg.seed,
        sea_models.emergency_of(cfg.vehicle, cfg.solver),
        sea_checks.planner_of(cfg.solver),
    )


def _closest(run) -> float:
    """Closest approach of the own ship to any target over the run, m (the score stage's metric)."""
    return float(score.metrics(run, "bench").min_distance_m.min())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenarios", nargs="+", default=["ship_head_on", "ship_crossing", "ship_overtaking"])
    ap.add_argument("--random", type=int, default=5, help="ship_random seeds 0..N-1 with 3 targets (0: none)")
    args = ap.parse_args(argv)
    experiment.register()
    cases = [(name, [f"scenario={name}"]) for name in args.scenarios]
    cases += [
        (f"ship_random s{k} n3", ["scenario=ship_random", f"scenario.seed={k}", "scenario.random.n_targets=3"])
        for k in range(args.random)
    ]
    print(
        f"{'scenario':<20} {'steps':>6} {'median ms':>10} {'p95 ms':>8} {'max ms':>8} "
        f"{'IPOPT median':>13} {'IPOPT p95':>10} {'ratio':>6} {'apart m':>8} {'closest m':>10}  target"
    )
    all_c, all_i = [], []
    for label, overrides in cases:
        with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
            cfg = experiment.build(compose("config", overrides=overrides))
        run = closed_loop(cfg)
        base = closed_loop(cfg, nlp_solver="ipopt")
        n = min(len(run.own), len(base.own))
        apart = float(np.hypot(*(run.own[:n, :2] - base.own[:n, :2]).T).max())
        closest = f"{_closest(run):.2f}/{_closest(base):.2f}"
        c, i = run.solve_ms, base.solve_ms
        all_c.append(c)
        all_i.append(i)
        ok = "ok" if np.median(c) <= 10 and np.percentile(c, 95) <= 30 else "MISS"
        print(
            f"{label:<20} {len(c):>6} {np.median(c):>10.2f} {np.percentile(c, 95):>8.2f} {c.max():>8.1f} "
            f"{np.median(i):>13.2f} {np.percentile(i, 95):>10.2f} {np.median(i) / np.median(c):>5.2f}x "
            f"{apart:>8.3f} {closest:>10}  median<=10, p95<=30: {ok}"
        )
    c, i = np.concatenate(all_c), np.concatenate(all_i)
    ok = "ok" if np.median(c) <= 10 and np.percentile(c, 95) <= 30 else "MISS"
    print(
        f"{'all steps':<20} {len(c):>6} {np.median(c):>10.2f} {np.percentile(c, 95):>8.2f} {c.max():>8.1f} "
        f"{np.median(i):>13.2f} {np.percentile(i, 95):>10.2f} {np.median(i) / np.median(c):>5.2f}x {'':>8} {'':>10}  "
        f"median<=10, p95<=30: {ok}"
    )


if __name__ == "__main__":
    main()
