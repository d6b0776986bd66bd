"""Stage cache: one joblib.Memory, keyed by the stage's inputs and its code.

Stages are module-level pure functions of plain data (dataclasses, arrays);
the key also holds a *code version*: a hash of the source files of the
stage's module and of every model module it lists in ``DEPENDS``, so editing
a stage or a model it uses invalidates its cached results.

Location: ``cache.dir`` from the config (made absolute), overridden by the
environment variable ``PIPELINE_CACHE_DIR``; default ``<project>/.cache/pipeline``.
joblib writes each entry atomically, so parallel multirun jobs can share it.
"""
from __future__ import annotations

import hashlib
import importlib
import inspect
import logging
import os
import pickle
import time
from functools import lru_cache
from pathlib import Path

from joblib import Memory

log = logging.getLogger("pipeline")
PROJECT_ROOT = Path(__file__).resolve().parent.parent


def cache_dir(configured: str | None) -> Path:
    env = os.environ.get("PIPELINE_CACHE_DIR")
    raw = env or configured or str(PROJECT_ROOT / ".cache" / "pipeline")
    return Path(raw).expanduser().resolve()


def memory(enabled: bool, configured: str | None) -> Memory:
    return Memory(str(cache_dir(configured)) if enabled else None, verbose=0)


@lru_cache(maxsize=None)
def code_version(module_name: str) -> str:
    """Hash of a stage module's source and of its declared model dependencies."""
    mod = importlib.import_module(module_name)
    h = hashlib.sha256()
    for dep in (mod, *getattr(mod, "DEPENDS", ())):
        h.update(dep.__name__.encode())
        h.update(Path(inspect.getsourcefile(dep)).read_bytes())
    return h.hexdigest()[:16]


def _invoke(module_name: str, func_name: str, code: str, args: tuple, kwargs: dict):
    del code  # part of the cache key only
    return getattr(importlib.import_module(module_name), func_name)(*args, **kwargs)


def run_stage(mem: Memory, name: str, func, *args, **kwargs):
    """Run ``func`` through the cache, logging whether it was recomputed.

    The inputs go through a pickle round trip first, so that an array handed
    on from a computed stage and the same array loaded from the cache (whose
    strides pickling normalises) give the same key.
    """
    cached = mem.cache(_invoke, ignore=[])
    if mem.location is not None:
        args, kwargs = pickle.loads(pickle.dumps((args, kwargs), protocol=pickle.HIGHEST_PROTOCOL))
    key = (func.__module__, func.__name__, code_version(func.__module__), args, kwargs)
    t0 = time.perf_counter()
    hit = mem.location is not None and cached.check_call_in_cache(*key)
    result = cached(*key)
    log.info("[%s] %s in %.3f s", name, "cache hit" if hit else "computed", time.perf_counter() - t0)
    return result
