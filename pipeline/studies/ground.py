"""The ground-risk trade-off study (the 2020 paper's Tables 4-5, measured beyond its one route).

(a) The risk / flight-time Pareto front of one route: a multirun over the trade-off weight mu
    (``python run.py -m experiment=groundrisk_pareto``); at its end ``ParetoReport`` writes
    ``<sweep>/groundrisk_pareto.csv|md`` and ``groundrisk_pareto.png`` with the paper's two points.
(b) The reduction factor over seeded origin-destination pairs across the city:

        python -m pipeline.studies.ground [--pairs 100] [--length-m 4600] [--time-ratio 1.22] [--seed 0]
                                        [--out outputs/ground_study] [OVERRIDE ...]

    Pairs: the start is a random populated cell, the goal ``length`` away in a random direction (again
    a populated cell).  For each, the direct path, then the least weight mu whose risk-minimised route
    takes at most ``time-ratio`` x the direct time (bisection on log10 mu, routes on the window that
    any such route must stay in: the ellipse of path length ``time-ratio x length`` around the two
    points, plus a margin); the reduction is direct risk / that route's risk.  Writes
    ``od_pairs.csv``, ``od_summary.md`` and ``od_reduction.png`` (distribution, map of the pairs).

The risk map is the one the ground run builds (same stages, through the stage cache), from the
project config composed with the overrides (default ``scenario=daejeon_delivery``).
"""

from __future__ import annotations

import argparse
import logging
import math
import multiprocessing as mp
import sys
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

import numpy as np
import pandas as pd
from hydra.experimental.callback import Callback

from config import budget
from config.errors import cli_main
from config.ground import models as ground_models
from models.fork_pool import available_cpus
from models.ground import route
from pipeline.aggregate import job_overrides, run_dirs
from pipeline.cache import store as pcache
from pipeline.compose import project_config
from reports import io
from reports.groundrisk_tables import GROUNDRISK_PAPER
from stages.ground import detect, simulate

log = logging.getLogger("pipeline")

# ------------------------------------------------------------------------------------------- (a)


def pareto_frame(sweep: Path) -> pd.DataFrame:
    """One row per job of a mu sweep: mu, risk and flight time of its risk-minimised route and of
    the direct path (from the run's Tables 4 and 5)."""

    rows = []
    for run in run_dirs(Path(sweep)):
        if not (run / "manifest.json").is_file():
            continue
        t4 = pd.read_csv(run / "tables" / "groundrisk_table04_path_risk.csv").set_index("path")
        t5 = pd.read_csv(run / "tables" / "groundrisk_table05_flight_time.csv").set_index("path")
        mu = float(job_overrides(run).get("solver.time_weight_per_s", "nan"))
        rows.append(
            {
                "time_weight_per_s": mu,
                "risk": t4.risk_per_operation.risk_minimised,
                "time_s": t5.flight_time_s.risk_minimised,
                "direct_risk": t4.risk_per_operation.direct,
                "direct_time_s": t5.flight_time_s.direct,
                "paper_direct_risk": t4.risk_paper.direct,
                "paper_direct_time_s": t5.flight_time_paper_s.direct,
                "paper_min_risk": t4.risk_paper.risk_minimised,
                "paper_min_time_s": t5.flight_time_paper_s.risk_minimised,
            }
        )
    frame = pd.DataFrame(rows).sort_values("time_weight_per_s", ignore_index=True)
    frame["reduction"] = frame.direct_risk / frame.risk
    frame["extra_time_pct"] = 100 * (frame.time_s / frame.direct_time_s - 1)
    return frame


def pareto_figure(frame: pd.DataFrame, path: Path, dpi: int = 120) -> Path:
    import matplotlib  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    fig, ax = plt.subplots(figsize=(8.5, 5.2))
    ax.plot(frame.time_s, frame.risk, "o-", color="C0", label="ours: risk-minimised route for each mu")
    same = frame.time_s.round(-1).astype(str) + " " + frame.risk.map("{:.2e}".format)  # near-equal routes
    for _, g in frame.groupby(same, sort=False):  # weights that give the same route share one label
        mus = g.time_weight_per_s
        label = f"{mus.iloc[0]:.0e}" if len(g) == 1 else f"{mus.min():.0e} .. {mus.max():.0e}"
        ax.annotate(
            label, (g.time_s.iloc[0], g.risk.iloc[0]), textcoords="offset points", xytext=(5, 4), fontsize=7, color="C0"
        )
    d = frame.iloc[0]
    ax.plot(d.direct_time_s, d.direct_risk, "s", color="C0", ms=8, label="ours: direct path")
    ax.plot(d.paper_direct_time_s, d.paper_direct_risk, "s", color="C3", ms=8, label="paper: direct (Tables 4-5)")
    ax.plot(d.paper_min_time_s, d.paper_min_risk, "*", color="C3", ms=13, label="paper: risk-minimised")
    ax.set_yscale("log")
    ax.set_xlabel("Flight time [s]")
    ax.set_ylabel("Risk [fatalities per operation]")
    ax.set_title("Ground risk against flight time, City Hall -> Daejeon Station (labels: mu [1/s])")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return io.save_figure(path, fig, dpi)


class ParetoReport(Callback):
    """Hydra callback of ``experiment=groundrisk_pareto``: the front's table and figure."""

    def on_multirun_end(self, config, **kwargs) -> None:
        sweep = Path(config.hydra.sweep.dir)
        if not sweep.is_dir():
            return
        frame = pareto_frame(sweep)
        if frame.empty:
            return
        io.write_csv(sweep / "groundrisk_pareto.csv", frame)
        io.write_text(sweep / "groundrisk_pareto.md", frame.to_markdown(index=False, floatfmt=".4g") + "\n")
        print(f"pareto: {pareto_figure(frame, sweep / 'groundrisk_pareto.png')}")


# ------------------------------------------------------------------------------------------- (b)


def risk_map(overrides):
    """(grid, risk map, exposure, uav, route params) of the composed ground config, through the cache."""

    cfg = project_config(["scenario=daejeon_delivery", *overrides])
    sc = cfg.scenario
    store = pcache.Cache(enabled=cfg.cache.enabled, configured_dir=cfg.cache.dir)
    uav, rp = ground_models.uav_of(cfg.vehicle), ground_models.route_of(cfg.solver)
    model = store.run("simulate", simulate.run, uav, ground_models.monte_carlo_of(sc.monte_carlo), sc.cell_m, cfg.seed)
    exp = store.run("detect:exposure", detect.exposure, ground_models.exposure_of(sc, budget.ground_max_cells(cfg)))
    risk = store.run("detect:risk", detect.risk, exp, model.kernel, uav)
    return exp.grid, risk, exp, uav, rp


def draw_pairs(grid, populated, n, length, seed):
    """``n`` (start, goal) points (m, grid CRS) ``length`` apart, both on populated cells."""
    rng = np.random.default_rng(seed)
    rows, cols = np.nonzero(populated)
    out = []
    while len(out) < n:
        k = rng.integers(len(rows))
        x0, y0 = grid.centre(np.array([rows[k]]), np.array([cols[k]]))
        a = rng.uniform(0, 2 * np.pi)
        x1, y1 = x0 + length * np.cos(a), y0 + length * np.sin(a)
        if not grid.contains(x1, y1)[0]:
            continue
        r1, c1 = grid.index(x1, y1)
        if populated[r1[0], c1[0]]:
            out.append((float(x0[0]), float(y0[0]), float(x1[0]), float(y1[0])))
    return out


def _window(grid, x0, y0, x1, y1, ratio, margin):
    """Row / col slices of the cells any path of length <= ratio x |p1 - p0| can reach (+ margin)."""
    d = math.hypot(x1 - x0, y1 - y0)
    semi_minor = 0.5 * d * math.sqrt(max(ratio**2 - 1.0, 0.0))
    pad = semi_minor + margin
    (ra, rb), (ca, cb) = grid.index(
        np.array([min(x0, x1) - pad, max(x0, x1) + pad]), np.array([max(y0, y1) + pad, min(y0, y1) - pad])
    )
    return slice(max(ra, 0), min(rb + 1, grid.nrows)), slice(max(ca, 0), min(cb + 1, grid.ncols))


def route_for(grid, risk, uav, rp, pair, mu, window):
    """The risk-minimised route for weight ``mu`` inside ``window``, scored on the full map."""

    x0, y0, x1, y1 = pair
    rs, cs = window
    cost = route.traversal_cost(risk[rs, cs], grid.cell, uav.speed_mean, uav.failure_rate, mu)
    (r0, r1), (c0, c1) = grid.index(np.array([x0, x1]), np.array([y0, y1]))
    cells = route.least_cost_path(
        cost, (r0 - rs.start, c0 - cs.start), (r1 - rs.start, c1 - cs.start), rp.fully_connected
    )
    px, py = grid.centre(cells[:, 0] + rs.start, cells[:, 1] + cs.start)
    px, py = np.r_[x0, px[1:-1], x1], np.r_[y0, py[1:-1], y1]
    return route.path_risk(px, py, grid, risk, uav.speed_mean, uav.failure_rate, rp.sample_step)


def reduction_at(grid, risk, uav, rp, pair, ratio, margin, iters=14, mu_range=(1e-14, 1e-6)):
    """Direct risk / risk of the least-mu route within ``ratio`` x the direct time (bisection)."""

    x0, y0, x1, y1 = pair
    direct = route.path_risk(
        np.array([x0, x1]), np.array([y0, y1]), grid, risk, uav.speed_mean, uav.failure_rate, rp.sample_step
    )
    limit = ratio * direct.time
    window = _window(grid, *pair, ratio, margin)
    lo, hi = math.log10(mu_range[0]), math.log10(mu_range[1])
    best = route_for(grid, risk, uav, rp, pair, 10**hi, window)
    low = route_for(grid, risk, uav, rp, pair, 10**lo, window)
    if low.time <= limit:  # the least-risk route already fits the time budget
        best, hi = low, lo
    else:
        for _ in range(iters):
            mid = 0.5 * (lo + hi)
            r = route_for(grid, risk, uav, rp, pair, 10**mid, window)
            if r.time <= limit:
                best, hi = r, mid
            else:
                lo = mid
    return {
        "direct_risk": direct.total,
        "direct_time_s": direct.time,
        "route_risk": best.total,
        "route_time_s": best.time,
        "time_weight_per_s": 10**hi,
        "reduction": direct.total / best.total if best.total > 0 else math.inf,
    }


def od_figure(frame, grid, exp, paper_reduction, length, ratio, path, dpi=120) -> Path:
    import matplotlib  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it
    from matplotlib.colors import LogNorm  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    fig, (ah, am) = plt.subplots(1, 2, figsize=(14, 6.2), gridspec_kw={"width_ratios": [1, 1.25]})
    bins = np.logspace(
        np.log10(min(1.0, float(frame.reduction.min())) * 0.95),
        max(np.log10(frame.reduction.max()), np.log10(paper_reduction)) + 0.1,
        30,
    )
    ah.hist(frame.reduction, bins=bins, color="C0", edgecolor="white")
    ah.axvline(paper_reduction, color="C3", ls="--", label=f"paper: {paper_reduction:.1f}x")
    ah.axvline(frame.reduction.median(), color="k", ls=":", label=f"median: {frame.reduction.median():.2f}x")
    ah.set_xscale("log")
    ah.set_xlabel(f"Risk reduction at <= +{100 * (ratio - 1):.0f} % flight time [direct / minimised]")
    ah.set_ylabel("Origin-destination pairs")
    ah.set_title(f"{len(frame)} seeded pairs, {length / 1000:.1f} km apart")
    ah.legend(fontsize=8)
    x0, y0, x1, y1 = grid.bounds
    am.imshow(
        np.ma.masked_less_equal(exp.exposed, 0),
        extent=(x0, x1, y0, y1),
        cmap="Greys",
        norm=LogNorm(vmin=0.01, vmax=max(float(exp.exposed.max()), 0.1)),
        alpha=0.6,
    )
    norm = LogNorm(vmin=1.0, vmax=max(paper_reduction, float(frame.reduction.max())))
    cmap = plt.get_cmap("viridis")
    for r in frame.itertuples():
        am.plot(
            [r.x0_m / 1000, r.x1_m / 1000],
            [r.y0_m / 1000, r.y1_m / 1000],
            color=cmap(norm(r.reduction)),
            lw=2.4 if r.reduction >= paper_reduction else 1.0,
        )
    am.images[0].set_extent((x0 / 1000, x1 / 1000, y0 / 1000, y1 / 1000))
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=am, label="Risk reduction [x]")
    am.set_aspect("equal")
    am.set_xlabel("Easting [km]")
    am.set_ylabel("Northing [km]")
    am.set_title(f"Pairs coloured by reduction (thick: >= {paper_reduction:.0f}x); grey: exposed people")
    return io.save_figure(path, fig, dpi)


_PAIR_TASK = None  # the pair function forked workers inherit (the risk map is not pickled)


def _pair_task(k):
    return _PAIR_TASK(k)


def _progress_map(n: int, jobs: int) -> list:
    """[_PAIR_TASK(0), ...] over forked workers, in order, with a progress bar (stderr, with ETA)."""

    from tqdm import tqdm  # lazy: start-up (tqdm about 0.1 s to import), only this path needs it

    bar = dict(total=n, desc="od pairs", unit="pair", disable=None)
    if jobs <= 1 or "fork" not in mp.get_all_start_methods():
        return [_pair_task(k) for k in tqdm(range(n), **bar)]

    try:  # a worker that dies breaks the pool (multiprocessing.Pool would wait for it forever)
        with ProcessPoolExecutor(jobs, mp_context=mp.get_context("fork")) as pool:
            return list(tqdm(pool.map(_pair_task, range(n)), **bar))
    except BrokenProcessPool:
        log.warning("a forked worker died; the %d pairs computed again in process", n)
        return [_pair_task(k) for k in tqdm(range(n), **bar)]


def od_study(args) -> Path:

    grid, risk, exp, uav, rp = risk_map(args.overrides)
    pairs = draw_pairs(grid, exp.residents > 0, args.pairs, args.length_m, args.seed)
    paper = GROUNDRISK_PAPER["direct"]["risk"] / GROUNDRISK_PAPER["risk_minimised"]["risk"]

    global _PAIR_TASK
    _PAIR_TASK = lambda k: reduction_at(grid, risk, uav, rp, pairs[k], args.time_ratio, args.margin_m)  # noqa: E731
    rows = _progress_map(len(pairs), args.jobs or available_cpus())
    frame = pd.DataFrame(
        [
            {"pair": k, "x0_m": p[0], "y0_m": p[1], "x1_m": p[2], "y1_m": p[3], **r}
            for k, (p, r) in enumerate(zip(pairs, rows))
        ]
    )
    frame["extra_time_pct"] = 100 * (frame.route_time_s / frame.direct_time_s - 1)
    out = io.writable_dir(args.out, "--out")
    io.write_csv(out / "od_pairs.csv", frame)
    q = frame.reduction.quantile([0.1, 0.5, 0.9])
    summary = pd.DataFrame(
        [
            {
                "pairs": len(frame),
                "length_m": args.length_m,
                "time_ratio": args.time_ratio,
                "reduction_p10": q[0.1],
                "reduction_median": q[0.5],
                "reduction_p90": q[0.9],
                "reduction_max": frame.reduction.max(),
                "share_reaching_paper_pct": 100 * (frame.reduction >= paper).mean(),
                "paper_reduction": paper,
                "extra_time_median_pct": frame.extra_time_pct.median(),
            }
        ]
    )
    io.write_text(out / "od_summary.md", summary.to_markdown(index=False, floatfmt=".3g") + "\n")
    io.write_json(out / "od_study.json", {"args": {k: v for k, v in vars(args).items() if k != "func"}})
    od_figure(frame, grid, exp, paper, args.length_m, args.time_ratio, out / "od_reduction.png")
    return out / "od_summary.md"


def main(argv=None) -> int:

    ap = argparse.ArgumentParser(prog="python -m pipeline.studies.ground", description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=100)
    ap.add_argument("--length-m", type=float, default=4600.0, help="direct distance of each pair (paper: ~4.6 km)")
    ap.add_argument("--time-ratio", type=float, default=1.22, help="flight-time budget / direct time (paper: 1.22)")
    ap.add_argument("--margin-m", type=float, default=1000.0, help="routing window beyond the time-budget ellipse")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=None, help="worker processes (default: the CPUs available)")
    ap.add_argument("--out", default="outputs/ground_study")
    ap.add_argument("overrides", nargs="*", help="project config overrides (e.g. scenario.building.seed=3)")
    args = ap.parse_args(argv)
    for name, ok, want in (
        ("--pairs", args.pairs >= 1, "an integer >= 1"),
        ("--length-m", args.length_m > 0, "> 0"),
        ("--time-ratio", args.time_ratio >= 1.0, ">= 1"),
        ("--margin-m", args.margin_m >= 0, ">= 0"),
        ("--seed", args.seed >= 0, ">= 0"),
    ):
        if not ok:
            sys.stderr.write(f"error: {name}: expected {want}\n")
            return 2
    return cli_main(lambda: f"od study: {od_study(args)}")


if __name__ == "__main__":
    sys.exit(main())
