"""Drive one composed experiment: the stage chain of its scenario kind.

Each kind owns its chain (``stages/<kind>/chain.py``); the driver hands it the
validated config, the stage cache and the run dir.  The run dir ends up with
``config_resolved.yaml``, ``results/``, ``tables/``, ``figures/``,
``run_log.json`` (each stage call: cache hit or computed, seconds, and other
wall-clock timings) and, last of all, ``manifest.json``: the stages in order
with their cache keys and every output file with its SHA-256.  A run dir
without a manifest is incomplete; the same config and code give the same
manifest bytes (``run_log.json`` is the one file outside that promise).
"""

from __future__ import annotations

import hashlib
import importlib
import logging
from pathlib import Path

from omegaconf import OmegaConf

from config import experiment
from models.air.flight.aircraft import available_types
from pipeline import compile_ahead as ahead
from pipeline import compile_progress
from pipeline.cache import store as cache
from pipeline.parent_watch import exit_with_parent
from reports import io

log = logging.getLogger("pipeline")

CHAINS = {
    "air": "stages.air.chain",
    "ground": "stages.ground.chain",
    "sea": "stages.sea.chain",
    "traffic": "stages.traffic.chain",
    "safety": "stages.safety.chain",
}


def preload(parent: int | None = None) -> None:
    """Import the chains of every kind and OpenAP's aircraft list: what a fresh job process spends
    its first seconds on (a launcher's workers call it while the sweep's jobs are being checked).
    ``parent``: the sweep's process, whose death ends this worker (:func:`pipeline.parent_watch.exit_with_parent`) even
    before it runs a job."""
    if parent is not None:
        exit_with_parent(parent)

    for module in CHAINS.values():
        importlib.import_module(module)
    available_types()


INPUTS = (".hydra/overrides.yaml",)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def kind_of(cfg: experiment.Config) -> str:
    kind = cfg.scenario.kind
    return getattr(kind, "value", kind)


def run(cfg: experiment.Config, run_dir, compile_ahead: bool = False) -> Path:
    """Run the chain for ``cfg`` into ``run_dir``; returns the manifest path.  ``compile_ahead``: a
    single run on a machine without the compiled kernels builds some of them in a second process
    (:mod:`pipeline.compile_ahead`; a sweep's jobs already share the cores)."""
    run_dir = Path(run_dir)
    (run_dir / "manifest.json").unlink(missing_ok=True)
    files = [io.write_text(run_dir / "config_resolved.yaml", OmegaConf.to_yaml(OmegaConf.structured(cfg)))]
    store = cache.Cache(cfg.cache.enabled, cfg.cache.dir)
    compile_progress.install()
    helper = ahead.start(kind_of(cfg)) if compile_ahead else None
    try:
        files += importlib.import_module(CHAINS[kind_of(cfg)]).run(cfg, store, run_dir)
    finally:
        if helper is not None:
            helper.kill()
            helper.wait()
    io.write_json(
        run_dir / "run_log.json",
        {
            "stages": [
                {
                    "stage": r.stage,
                    "key": r.key,
                    "cache": "hit" if r.hit else "computed",
                    "seconds": round(r.seconds, 4),
                }
                for r in store.records
            ],
            "timings": store.timings,
        },
    )
    manifest = {
        "scenario": cfg.scenario.name,
        "kind": kind_of(cfg),
        "stages": [{"stage": r.stage, "key": r.key} for r in store.records],
        "run_log": "run_log.json (cache hits and wall-clock times; not covered by the hashes)",
        "files": {str(p.relative_to(run_dir)): _sha256(p) for p in sorted(set(files))},
        # what a study reads of the job besides its outputs: Hydra's overrides, which group and label it
        "inputs": {rel: _sha256(run_dir / rel) for rel in INPUTS if (run_dir / rel).is_file()},
    }
    return io.write_json(run_dir / "manifest.json", manifest)
