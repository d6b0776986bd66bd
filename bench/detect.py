"""Benchmark: pairwise detection at traffic scale, grid vs brute force.

Traffic as in shared/peers/bluesky.md: uniform square, "busy" = 1 aircraft
per 100 nmi^2, heading U[0, 360), ground speed U[380, 500] kt, altitude
U[FL300, FL400], 20 % climbing or descending at 500-2500 fpm.

Two passes per N:
* CA  - continuous 5 nmi / 1000 ft / 300 s cylinder criterion (BlueSky's);
* DWC - DO-365 DWC with DAIDALUS semantics: reach-grid prefilter, then the
  full three-level evaluation of the survivors.
Brute force (all pairs, numpy) is the baseline, run up to --brute-max
aircraft; its pairs must equal the grid's.  The thesis' literal 5 nmi
adjacent-cell grid is run too and its missed fraction reported.

    python bench/detect.py [--sizes 1000 5000 20000 50000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from config.air import models as air_models  # noqa: E402
from models import units as u  # noqa: E402
from models.air.traffic.generator import random_traffic as traffic  # noqa: E402
from models.air.wellclear import dwc as wc  # noqa: E402
from models.air.wellclear import neighbours as nb  # noqa: E402
from pipeline.replay.inputs import load_detector  # noqa: E402

CA = dict(R=5 * u.NMI, H=1000 * u.FT, T=300.0)


def timed(fn, repeat):
    out, times = None, []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, statistics.median(times)


def dwc_eval(states, i, j, alerter):
    d = states[i] - states[j]
    res = wc.evaluate(tuple(d[:, k] for k in range(3)), tuple(d[:, k] for k in range(3, 6)), alerter)
    conflict = res.levels[0].conflict | res.levels[0].violation_now
    return i[conflict], j[conflict], int((res.alert_level > 0).sum())


def dwc_grid(states, alerter, prefilter):
    i, j = nb.grid_pairs(states, **prefilter)
    return dwc_eval(states, i, j, alerter)


def dwc_brute(states, alerter, block=1_000_000):
    n = len(states)
    ii, jj = np.triu_indices(n, 1)
    keep_i, keep_j, alerts = [], [], 0
    for a in range(0, len(ii), block):
        ci, cj, ca = dwc_eval(states, ii[a : a + block], jj[a : a + block], alerter)
        keep_i.append(ci)
        keep_j.append(cj)
        alerts += ca
    return np.concatenate(keep_i), np.concatenate(keep_j), alerts


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 5000, 20000, 50000])
    ap.add_argument("--density", type=float, default=100.0, help="nmi^2 per aircraft (busy = 100)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--brute-max", type=int, default=20000, help="largest N for the CA brute force")
    ap.add_argument("--dwc-brute-max", type=int, default=2000, help="largest N for the DWC brute force")
    args = ap.parse_args(argv)

    det = load_detector()
    alerter = air_models.alerter_of(det)
    prefilter = dict(
        R=max(t.dthr for t in alerter.levels),
        H=max(t.zthr for t in alerter.levels),
        T=alerter.lookahead,
        kh=max(t.tthr for t in alerter.levels),
    )
    nb.grid_pairs(traffic(5000), **CA)  # compile / load the kernels
    nb.grid_pairs(traffic(100), **CA)

    head = (
        f"{'pass':<4} {'N':>7} {'grid s':>9} {'brute s':>9} {'ratio':>8} {'pairs':>7} {'alerts':>7} "
        f"{'thesis-grid missed':>19}"
    )
    print(f"density: 1 aircraft per {args.density:g} nmi^2; median of {args.repeat}; 2-core machine")
    print(head)
    print("-" * len(head))
    for n in args.sizes:
        st = traffic(n, args.density)
        (gi, gj), t_grid = timed(lambda: nb.grid_pairs(st, **CA), args.repeat)
        thesis = nb.grid_pairs(st, cell=5 * u.NMI, sub=1, **CA)
        missed = 1 - len(thesis[0]) / max(len(gi), 1)
        if n <= args.brute_max:
            (bi, bj), t_brute = timed(lambda: nb.brute_force_pairs(st, **CA), 1)
            assert np.array_equal(bi, gi) and np.array_equal(bj, gj), "grid and brute force disagree (CA)"
            brute, ratio = f"{t_brute:9.3f}", f"{t_brute / t_grid:7.0f}x"
        else:
            brute, ratio = f"{'-':>9}", f"{'-':>8}"
        print(f"{'CA':<4} {n:>7} {t_grid:9.4f} {brute} {ratio} {len(gi):>7} {len(gi):>7} {missed:>18.1%}")

        (di, dj, alerts), t_dgrid = timed(lambda: dwc_grid(st, alerter, prefilter), args.repeat)
        if n <= args.dwc_brute_max:
            (bi, bj, b_alerts), t_dbrute = timed(lambda: dwc_brute(st, alerter), 1)
            order_g, order_b = np.lexsort((dj, di)), np.lexsort((bj, bi))
            assert np.array_equal(di[order_g], bi[order_b]) and np.array_equal(dj[order_g], bj[order_b])
            assert alerts == b_alerts
            brute, ratio = f"{t_dbrute:9.3f}", f"{t_dbrute / t_dgrid:7.0f}x"
        else:
            brute, ratio = f"{'-':>9}", f"{'-':>8}"
        print(f"{'DWC':<4} {n:>7} {t_dgrid:9.4f} {brute} {ratio} {len(di):>7} {alerts:>7} {'':>19}")
    print(
        "pairs: CA = cylinder conflicts within 300 s; DWC = pairs with a predicted preventive-volume loss "
        "within 180 s; alerts: DWC pairs with alert level >= 1 now."
    )
    print(
        "reference (shared/peers/bluesky.md, same machine kind): BlueSky C++ StateBased 1.06 s at 5k, "
        "17.1 s at 20k; a quick numpy reach grid 0.40 s at 20k."
    )


if __name__ == "__main__":
    main()
