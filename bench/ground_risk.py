"""Benchmark: ground-risk building blocks at the sizes of issue 5.

Rows: 10^6 ballistic descents (closed form, with the Monte Carlo draws and
the kernel histogram) against the vectorised coupled-ODE integration of the
same draws; a 1000 x 1000 risk map by FFT correlation against scipy's direct
correlation; one minimum-risk route across a 1000 x 1000 map.  Target on
this 2-core machine: each <= 10 s.

    python bench/ground_risk.py [--samples 1000000] [--size 1000] [--ode-samples 100000]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from models.ground import impact, riskmap, route  # noqa: E402
from models.ground.raster import Grid  # noqa: E402

PARAMS = dict(
    cd_mean=0.9,
    cd_sd=0.2,
    cd_min=0.05,
    speed_mean=18,
    speed_sd=2.5,
    vs_mean=0,
    vs_sd=1,
    height_mean=50,
    height_sd=5,
    wind_sigma=1.32565655311,
)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=1_000_000)
    ap.add_argument("--ode-samples", type=int, default=100_000)
    ap.add_argument("--size", type=int, default=1000)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)
    rows = []

    def mc(n, model):
        d = impact.draw(np.random.default_rng(1), n, **PARAMS)
        imp = impact.fall(d, 3.75, 0.1, model=model, alpha=0.0397, e0=110.0)
        return impact.kernel(imp, 20.0, None)

    k, t_cf = timed(lambda: mc(args.samples, "casex"))
    _, t_ode = timed(lambda: mc(args.ode_samples, "ode"))
    t_ode_scaled = t_ode * args.samples / args.ode_samples
    rows.append(
        (
            "descent MC + kernel (closed form)",
            f"{args.samples:,} samples",
            t_cf,
            f"ODE RK4 {t_ode:.2f} s for {args.ode_samples:,} (~{t_ode_scaled:.0f} s scaled)",
            t_ode_scaled / t_cf,
        )
    )

    n = args.size
    exposed = rng.gamma(0.5, 4.0, (n, n)) * (rng.random((n, n)) < 0.6)
    r, t_fft = timed(lambda: riskmap.risk_map(exposed, 20.0, k.k_fat, 0.83))
    direct, t_dir = timed(lambda: ndimage.correlate(exposed / 400.0, k.k_fat, mode="constant") * 0.83)
    assert np.allclose(r, direct, rtol=1e-6, atol=1e-12)
    rows.append(
        (
            "risk map (FFT correlation)",
            f"{n}x{n}, kernel {k.k_fat.shape[0]}x{k.k_fat.shape[1]}",
            t_fft,
            f"direct correlation {t_dir:.2f} s",
            t_dir / t_fft,
        )
    )

    g = Grid(0.0, n * 20.0, 20.0, n, n, "EPSG:5179")
    cost = route.traversal_cost(r, 20.0, 18.0, 1e-4 / 3600, 1e-10)
    cells, t_route = timed(lambda: route.least_cost_path(cost, (n // 10, n // 10), (n - n // 10, n - n // 10), True))
    pr, t_score = timed(lambda: route.path_risk(*g.centre(cells[:, 0], cells[:, 1]), g, r, 18.0, 1e-4 / 3600, 1.0))
    rows.append(
        (
            "one risk-minimised route (MCP) + path risk",
            f"{n}x{n}, {len(cells)} cells",
            t_route + t_score,
            "-",
            float("nan"),
        )
    )

    w = max(len(x[0]) for x in rows)
    print(f"{'task':<{w}}  {'size':<26} {'time s':>8}  {'target':>7}  baseline (same run)")
    for name, size, t, base, ratio in rows:
        ok = "ok" if t <= 10.0 else "MISS"
        extra = f"{base}, ratio {ratio:.0f}x" if np.isfinite(ratio) else base
        print(f"{name:<{w}}  {size:<26} {t:8.3f}  {'<=10 ' + ok:>7}  {extra}")


if __name__ == "__main__":
    main()
