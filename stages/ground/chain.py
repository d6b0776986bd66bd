"""The ground chain: simulate (descent Monte Carlo, impact kernel) -> detect (exposure, risk map)
-> resolve (routes) -> score -> plot; called by the pipeline driver with the stage cache."""

from __future__ import annotations

import logging
from pathlib import Path

from config import budget, experiment
from config.errors import require_finite
from config.ground import models as ground_models
from reports import ground_results, groundrisk_tables, io
from stages.deferred import Deferred
from stages.ground import detect, resolve, score, simulate

PLOT = Deferred("stages.ground.plot", "render")  # matplotlib only when the figures are drawn

log = logging.getLogger("pipeline")


def run(cfg: experiment.Config, store, run_dir: Path) -> list[Path]:
    sc = cfg.scenario
    uav, rp = ground_models.uav_of(cfg.vehicle), ground_models.route_of(cfg.solver)
    ends = ground_models.endpoints_of(sc)
    model = store.run("simulate", simulate.run, uav, ground_models.monte_carlo_of(sc.monte_carlo), sc.cell_m, cfg.seed)
    log.info(
        "[simulate] %d descents (%s), kernel %dx%d cells, mean P_fat|impact %.3f",
        len(model.distance),
        sc.monte_carlo.model.value,
        *model.kernel.p_fall.shape,
        model.mean_p_fat,
    )
    exp = store.run("detect:exposure", detect.exposure, ground_models.exposure_of(sc, budget.ground_max_cells(cfg)))
    log.info(
        "[detect] exposure: %d x %d cells, %.0f residents, %.0f in cars, max %.1f exposed per cell",
        *exp.grid.shape,
        float(exp.residents.sum()),
        float(exp.cars.sum()),
        float(exp.exposed.max()),
    )
    risk = store.run("detect:risk", detect.risk, exp, model.kernel, uav)
    paths = store.run("resolve", resolve.run, exp.grid, risk, ends, uav, rp)
    scores = store.run("score", score.run, paths, exp.grid, risk, uav, rp)
    for name, s in scores.items():
        require_finite(f"results.{name} path risk", [s.total, s.time, s.length])
        log.info("[score] %s: %.4e fatalities per operation, %.1f s, %.0f m", name, s.total, s.time, s.length)
    files = ground_results.write(run_dir, exp, risk, model, scores)
    files += groundrisk_tables.groundrisk_tables(cfg.vehicle, scores, run_dir / "tables")
    if cfg.plot.enabled:
        xy = resolve.endpoints(ends, exp.grid)
        pngs = store.run("plot", PLOT, model, exp, risk, paths, scores, uav, xy, sc.title or sc.name, cfg.plot.dpi)
        files += io.write_pngs(run_dir / "figures", pngs)
    return files
