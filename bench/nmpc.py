"""Benchmark: closed-loop NMPC solve time per control step on each ship scenario.

For every scenario the full closed loop runs (radar, PDAF, COLREGs, NMPC with
warm start); the table gives the per-step IPOPT solve time (median, p95, max)
and, as the baseline measured in the same run, a cold-start solve of the same
problems on every 10th recorded state.  Target on this 2-core machine:
median <= 10 ms, p95 <= 50 ms (real time needs < 100 ms at Ts = 0.1 s).

    python bench/nmpc.py [--scenarios ship_head_on ship_crossing ship_overtaking]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from hydra import compose, initialize_config_dir  # noqa: E402

from config import experiment, sea  # noqa: E402
from models.sea import nmpc, usv  # noqa: E402
from stages.sea import simulate  # noqa: E402


def cold_times(run, cfg, every=10):
    v, s = cfg.vehicle, cfg.solver
    p = sea.usv_of(v)
    ctrl = nmpc.NMPC(p, sea.nmpc_of(v, s, len(run.target_ids)))  # the closed loop's own settings
    u_ref = np.array([usv.steady_surge_force(run.speed, p), 0.0])
    out = []
    for k in range(0, len(run.t), every):
        goal = run.waypoints[-1]
        refs = simulate.reference(run.own[k], goal, run.speed, s.horizon, s.ts_s)
        ctrl.reset()
        t0 = time.perf_counter()
        ctrl.solve(run.own[k], refs, u_ref, run.tracks[k])
        out.append((time.perf_counter() - t0) * 1e3)
    return np.array(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenarios", nargs="+", default=["ship_head_on", "ship_crossing", "ship_overtaking"])
    args = ap.parse_args(argv)
    experiment.register()
    print(f"{'scenario':<18} {'steps':>6} {'median ms':>10} {'p95 ms':>8} {'max ms':>8} {'failed':>7} "
          f"{'cold median ms':>15} {'ratio':>6}  target")
    for name in args.scenarios:
        with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
            cfg = experiment.build(compose("config", overrides=[f"scenario={name}"]))
        enc = simulate.encounter_of(cfg.scenario)
        run = simulate.run(enc, sea.usv_of(cfg.vehicle), sea.nmpc_of(cfg.vehicle, cfg.solver, len(enc.targets)),
                           sea.avoidance_of(cfg.vehicle, cfg.solver), sea.radar_of(cfg.detector), cfg.seed,
                           sea.emergency_of(cfg.vehicle, cfg.solver))
        med, p95, mx = np.median(run.solve_ms), np.percentile(run.solve_ms, 95), run.solve_ms.max()
        cold = np.median(cold_times(run, cfg))
        ok = "ok" if med <= 10 and p95 <= 50 else "MISS"
        print(f"{name:<18} {len(run.t):>6} {med:>10.2f} {p95:>8.2f} {mx:>8.1f} {int((~run.solve_ok).sum()):>7} "
              f"{cold:>15.2f} {cold / med:>5.1f}x  median<=10, p95<=50: {ok}")


if __name__ == "__main__":
    main()
