"""Run one composed experiment: the stage chain of its scenario kind.

Each kind names its chain; every stage goes through the cache
(:mod:`pipeline.cache`) and receives plain data only.  The run dir ends up
with the config snapshot, ``results/``, ``tables/``, ``figures/`` and, last
of all, ``manifest.json`` listing every file with its SHA-256: a run dir
without a manifest is incomplete.
"""
from __future__ import annotations

import hashlib
import logging
import time
from pathlib import Path

from omegaconf import OmegaConf

from pipeline import cache, io, results, schema, tables
from stages.air import detect, plot, simulate

log = logging.getLogger("pipeline")

CHAINS = {
    "air": ("simulate", "detect", "plot"),
    "ground": ("simulate", "detect", "resolve", "score", "plot"),
    # the sea loop runs detect, resolve and recover inside simulate, every radar scan / control step
    "sea": ("simulate", "detect", "resolve", "recover", "score", "plot"),
}


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def run_air(cfg: schema.Config, run_dir: Path) -> list[Path]:
    mem = cache.memory(cfg.cache.enabled, cfg.cache.dir)
    sim = cache.run_stage(mem, "simulate", simulate.run, cfg.scenario, cfg.vehicle)
    log.info("[simulate] %d aircraft, %d steps of %.1f s", len(sim.traj.ids), len(sim.traj.t), cfg.scenario.dt_s)
    det = cache.run_stage(mem, "detect", detect.run, sim, cfg.detector)
    log.info("[detect] %s: %d pair-steps evaluated, max WCS %d", cfg.detector.name, det.n_candidates,
             int(det.wcs.max()) if det.wcs.size else 0)
    files = results.write(run_dir, sim, det)
    snap = None
    if cfg.detector.kind == schema.DetectorKind.dwc:
        from pipeline import schema_daa
        from stages.air import bands as abands

        conf = cfg.solver if isinstance(cfg.solver, schema_daa.BandsConf) else schema_daa.load(
            schema_daa.DEFAULT_BANDS, schema_daa.BandsConf, schema_daa.validate_bands)
        snap = cache.run_stage(mem, "bands", abands.run, sim, det.wcs, cfg.detector, conf, cfg.plot.bands_time_s)
        if snap is not None:
            from pipeline import bands_table

            files += [io.write_text(run_dir / "results" / "bands.csv", bands_table.to_csv_text(snap.bands)),
                      io.write_text(run_dir / "results" / "resolutions.csv",
                                    bands_table.to_csv_text(snap.resolutions))]
            log.info("[bands] ownship at t = %.0f s: %d intervals over 4 dimensions", snap.time_s, len(snap.bands))
    files += tables.config_tables(cfg, run_dir / "tables")
    outcome = None
    if cfg.solver is not None:
        outcome = _resolve_air(cfg, mem, sim, det, run_dir)
        files += outcome["files"]
    if cfg.plot.enabled:
        title = cfg.scenario.title or cfg.scenario.name
        figs = {k: v for k, v in (outcome or {}).items() if k != "files"}
        pngs = cache.run_stage(mem, "plot", plot.render, sim, det, snap, figs, cfg.scenario.name, title, cfg.plot.dpi)
        for fname, data in pngs.items():
            files.append(io.atomic_write(run_dir / "figures" / fname, lambda p, d=data: p.write_bytes(d)))
    return files


def _resolve_air(cfg: schema.Config, mem, sim, det, run_dir: Path) -> dict:
    """resolve -> recover -> score for an air run with a solver; the cost tables."""
    from stages.air import recover as arecover
    from stages.air import resolve as aresolve
    from stages.air import score as ascore

    sc = cfg.scenario
    resolved = cache.run_stage(mem, "resolve", aresolve.run, sim, det.wcs, sc, cfg.vehicle, cfg.detector,
                               cfg.solver, cfg.cost, cfg.recover)
    if not resolved.candidates:
        log.info("[resolve] %s", resolved.reason)
        return {"files": [], "recovered": (), "resolved": resolved, "costs": None}
    log.info("[resolve] %d candidates from t = %.0f s (CPA at %.0f s): %s", len(resolved.candidates),
             resolved.ctx.t_alert, resolved.ctx.t_cpa,
             ", ".join(f"{c.name} {c.value:.1f}{' (conflict)' if c.conflict else ''}" for c in resolved.candidates))
    recovered = cache.run_stage(mem, "recover", arecover.run, sim, resolved, sc, cfg.vehicle, cfg.detector,
                                cfg.cost, cfg.recover, cfg.solver)
    case_key = sc.name.split("_")[0]
    costs = cache.run_stage(mem, "score", ascore.run, recovered, resolved, case_key, cfg.cost)
    chosen = costs[costs.chosen].iloc[0]
    log.info("[score] chosen %s (cost %.4g, return at CPA %+.0f s)", chosen.resolution, chosen.cost,
             chosen.return_offset_s)
    files = tables.resolution_tables(costs, recovered, sc, run_dir / "tables")
    summary = costs.assign(case=sc.name, solver=cfg.solver.name, t_alert_s=resolved.ctx.t_alert,
                           t_cpa_s=resolved.ctx.t_cpa)
    files.append(io.write_csv(run_dir / "results" / "resolution_summary.csv", summary))
    return {"files": files, "recovered": recovered, "resolved": resolved, "costs": costs,
            "offsets": _offset_wcs(cfg, mem, sim, resolved, recovered, costs)}


def _offset_wcs(cfg, mem, sim, resolved, recovered, costs):
    """The chosen resolution's WCS with its return at CPA, CPA-5 s and CPA-10 s (thesis Figs. 37-38)."""
    from stages.air import recover as arecover

    name = costs[costs.chosen].resolution.iloc[0]
    rec = next(r for r in recovered if r.name == name)
    offsets = [0.0, -cfg.recover.step_s, -2 * cfg.recover.step_s]
    t, w = cache.run_stage(mem, "recover:offsets", arecover.offset_flights,
                           sim, resolved, rec, cfg.scenario, cfg.vehicle, cfg.detector, cfg.recover, offsets,
                           cfg.solver)
    return {"name": name, "offsets": offsets, "t": t, "wcs": w}


def run_ground(cfg: schema.Config, run_dir: Path) -> list[Path]:
    from pipeline import ground_results
    from stages.ground import detect as gdetect
    from stages.ground import plot as gplot
    from stages.ground import resolve as gresolve
    from stages.ground import score as gscore
    from stages.ground import simulate as gsimulate

    sc, veh, sol = cfg.scenario, cfg.vehicle, cfg.solver
    mem = cache.memory(cfg.cache.enabled, cfg.cache.dir)
    model = cache.run_stage(mem, "simulate", gsimulate.run, veh, sc.monte_carlo, sc.cell_m, cfg.seed)
    log.info("[simulate] %d descents (%s), kernel %dx%d cells, mean P_fat|impact %.3f", len(model.distance),
             sc.monte_carlo.model.value, *model.kernel.p_fall.shape, model.mean_p_fat)
    exp = cache.run_stage(mem, "detect:exposure", gdetect.exposure, sc)
    log.info("[detect] exposure: %d x %d cells, %.0f residents, %.0f in cars, max %.1f exposed per cell",
             *exp.grid.shape, float(exp.residents.sum()), float(exp.cars.sum()), float(exp.exposed.max()))
    risk = cache.run_stage(mem, "detect:risk", gdetect.risk, exp, model.kernel, veh)
    paths = cache.run_stage(mem, "resolve", gresolve.run, exp.grid, risk, sc, veh, sol)
    scores = cache.run_stage(mem, "score", gscore.run, paths, exp.grid, risk, veh, sol)
    for name, s in scores.items():
        log.info("[score] %s: %.4e fatalities per operation, %.1f s, %.0f m", name, s.total, s.time, s.length)
    files = ground_results.write(run_dir, exp, risk, model, scores)
    files += tables.groundrisk_tables(veh, scores, run_dir / "tables")
    if cfg.plot.enabled:
        t0 = time.perf_counter()
        ends = gresolve.endpoints(sc, exp.grid)
        files += gplot.run(model, exp, risk, paths, scores, veh, ends, sc.title or sc.name, run_dir / "figures",
                           cfg.plot.dpi)
        log.info("[plot] %.3f s", time.perf_counter() - t0)
    return files


def run_sea(cfg: schema.Config, run_dir: Path) -> list[Path]:
    import numpy as np

    from stages.sea import plot as splot
    from stages.sea import score as sscore
    from stages.sea import simulate as ssim

    sc = cfg.scenario
    mem = cache.memory(cfg.cache.enabled, cfg.cache.dir)
    sim = cache.run_stage(mem, "simulate", ssim.run, sc, cfg.vehicle, cfg.solver, cfg.detector, cfg.seed)
    fails = int((~sim.solve_ok).sum())
    log.info("[simulate] %d control steps, NMPC median %.1f ms, p95 %.1f ms, %d failed solves (fallback used), "
             "%d trigger events", len(sim.t), float(np.median(sim.solve_ms)), float(np.percentile(sim.solve_ms, 95)),
             fails, len(sim.events))
    metrics = sscore.metrics(sim, sc.name)
    for _, row in metrics.iterrows():
        log.info("[score] %s: min distance %.1f m (safety %.0f m), collision %s, COLREGs %s", row.encounter,
                 row.min_distance_m, row.safety_radius_m, row.collision, row.colregs_compliant)
    rmse = cache.run_stage(mem, "score:pdaf_validation", sscore.pdaf_validation_rmse, cfg.detector)
    res = run_dir / "results"
    files = [io.write_csv(res / "ship_encounter_metrics.csv", metrics),
             io.write_csv(res / "pdaf_validation_rmse.csv", rmse),
             io.write_json(res / "events.json", {"events": sim.events, "arrived_t": sim.arrived_t,
                                                  "nmpc_failed_solves": fails,
                                                  "nmpc_solve_ms": {"median": float(np.median(sim.solve_ms)),
                                                                    "p95": float(np.percentile(sim.solve_ms, 95)),
                                                                    "max": float(sim.solve_ms.max())}})]
    files += tables.ship_tables(cfg, rmse, run_dir / "tables")
    if cfg.plot.enabled:
        name, title = sc.name, sc.title or sc.name
        if sc.file is not None:
            name, title = f"{sc.name}_case{int(sc.case):02d}", f"{title} {int(sc.case)} ({Path(sc.file).name})"
        files += splot.run(sim, name, title, run_dir / "figures", cfg.plot.dpi)
        truth, est, scans = sscore.pdaf_validation_run(cfg.detector, 0)
        fig = run_dir / "figures" / "ship_fig11_pdaf.png"
        splot.pdaf_figure(truth, est, scans, "PDAF validation (Table 3), seed 0", fig, cfg.plot.dpi)
        files.append(fig)
    return files


RUNNERS = {"air": run_air, "ground": run_ground, "sea": run_sea}


def kind_of(cfg: schema.Config) -> str:
    kind = cfg.scenario.kind
    return getattr(kind, "value", kind)


def run(cfg: schema.Config, run_dir) -> Path:
    """Run the chain for ``cfg`` into ``run_dir``; returns the manifest path."""
    run_dir = Path(run_dir)
    (run_dir / "manifest.json").unlink(missing_ok=True)
    io.write_text(run_dir / "config_resolved.yaml", OmegaConf.to_yaml(OmegaConf.structured(cfg)))
    files = RUNNERS[kind_of(cfg)](cfg, run_dir)
    files.append(run_dir / "config_resolved.yaml")
    manifest = {
        "scenario": cfg.scenario.name,
        "chain": list(CHAINS[kind_of(cfg)]),
        "files": {str(p.relative_to(run_dir)): _sha256(p) for p in sorted(files)},
    }
    return io.write_json(run_dir / "manifest.json", manifest)
