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
    schema.ScenarioKind.air: ("simulate", "detect", "plot"),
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
    files += tables.config_tables(cfg, run_dir / "tables")
    if cfg.plot.enabled:
        t0 = time.perf_counter()
        files += plot.run(sim, det, cfg.scenario.name, cfg.scenario.title or cfg.scenario.name,
                          run_dir / "figures", cfg.plot.dpi)
        log.info("[plot] %.3f s", time.perf_counter() - t0)
    return files


RUNNERS = {schema.ScenarioKind.air: run_air}


def run(cfg: schema.Config, run_dir) -> Path:
    """Run the chain for ``cfg`` into ``run_dir``; returns the manifest path."""
    run_dir = Path(run_dir)
    (run_dir / "manifest.json").unlink(missing_ok=True)
    io.write_text(run_dir / "config_resolved.yaml", OmegaConf.to_yaml(OmegaConf.structured(cfg)))
    files = RUNNERS[cfg.scenario.kind](cfg, run_dir)
    files.append(run_dir / "config_resolved.yaml")
    manifest = {
        "scenario": cfg.scenario.name,
        "chain": list(CHAINS[cfg.scenario.kind]),
        "files": {str(p.relative_to(run_dir)): _sha256(p) for p in sorted(files)},
    }
    return io.write_json(run_dir / "manifest.json", manifest)
