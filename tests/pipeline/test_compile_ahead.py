"""The helper that compiles the recovery kernels on a machine's first run (pipeline.compile_ahead)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from config.errors import UserError
from pipeline import compile_ahead

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

ROOT = Path(__file__).resolve().parents[2]

# a job's band computation that needs recovery bands: which kernels does it still compile?
JOB = """
import json, sys
import numpy as np
from numba.core import event
from config.resolvers import models as resolver_models
from config.air.models import alerter_of
from models.air.bands.solver import BandsSolver
from pipeline.replay.inputs import load_bands, load_detector
import numba
built = []
class Seen(event.Listener):
    def on_start(self, ev):
        built.append(ev.data["dispatcher"].py_func.__qualname__)
    def on_end(self, ev):
        pass
event.register("numba:compile", Seen())
solver = BandsSolver(resolver_models.bands_params_of(load_bands(), kinematic=True))
own = np.array([0.0, 0.0, 3000.0, 0.0, 128.0, 0.0])
intr = np.array([[0.0, 1500.0, 3000.0, 0.0, -128.0, 0.0]])
res = solver.compute(own, intr, [alerter_of(load_detector())])
numba.njit(lambda x: x + 1)(1)  # a compilation the listener must see
print(json.dumps({"built": built, "recovery": bool(res["alt"].recovery_computed)}))
"""


def _env(cache: Path) -> dict:
    return {**os.environ, "NUMBA_CACHE_DIR": str(cache), "PYTHONPATH": str(ROOT)}


def _cache_without_the_helpers_kernels(dest: Path) -> None:
    """This checkout's numba cache (as warm as the run has made it) less the recovery search and the
    level-out samples, so the helper builds those two and the job compiles only what the cache lacks."""
    import models  # noqa: F401  the versioned cache folder, in the environment

    dest.mkdir()
    src = Path(os.environ.get("NUMBA_CACHE_DIR", dest))
    for f in src.rglob("*") if src != dest else ():
        if f.is_file() and not f.name.startswith(("search.recovery-", "maneuvers.alt_samples-")):
            target = dest / f.relative_to(src)
            target.parent.mkdir(parents=True, exist_ok=True)
            try:
                shutil.copy2(f, target)
            except OSError:  # replaced by another worker meanwhile: compiled again if needed
                pass


def test_the_helper_builds_what_the_job_then_loads(tmp_path):
    """After the helper, a job that needs recovery bands compiles neither the recovery search nor the
    level-out samples: the helper built the very specialisations the job calls (same types)."""
    cache = tmp_path / "numba"
    _cache_without_the_helpers_kernels(cache)
    assert compile_ahead.cold(str(cache))
    subprocess.run(
        [sys.executable, "-m", "pipeline.compile_ahead", str(os.getpid())],
        cwd=ROOT,
        env=_env(cache),
        check=True,
        timeout=600,
    )
    assert not compile_ahead.cold(str(cache))
    done = subprocess.run(
        [sys.executable, "-c", JOB], cwd=ROOT, env=_env(cache), capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr[-2000:]
    import json

    out = json.loads(done.stdout.strip().splitlines()[-1])
    assert out["recovery"], "the canned job must reach the recovery search, or this test shows nothing"
    assert "<lambda>" in out["built"]  # the listener sees the job's compilations
    assert "recovery" not in out["built"] and "alt_samples" not in out["built"], out["built"]


def test_the_helper_ends_with_the_job(tmp_path):
    """A job that dies without stopping its helper (kill -9) leaves no helper behind."""
    code = (
        "import os, sys; sys.path.insert(0, %r)\n"
        "from pipeline import compile_ahead\n"
        "p = compile_ahead.start('air'); print(p.pid, flush=True); os._exit(9)\n" % str(ROOT)
    )
    cache = tmp_path / "numba"
    cache.mkdir()
    done = subprocess.run(
        [sys.executable, "-c", code], env=_env(cache), capture_output=True, text=True, timeout=120, check=False
    )
    assert done.returncode == 9, done.stderr[-2000:]
    pid = int(done.stdout.split()[0])
    deadline = time.monotonic() + 15.0
    while time.monotonic() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.2)
    os.kill(pid, 9)
    pytest.fail(f"the helper {pid} outlived its job by 15 s")


def test_the_switch_and_the_kinds(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    assert compile_ahead.start("sea") is None  # no bands: no helper
    monkeypatch.setenv("DAA_COMPILE_AHEAD", "0")
    assert compile_ahead.start("air") is None
    monkeypatch.setenv("DAA_COMPILE_AHEAD", "yes")
    with pytest.raises(UserError, match="DAA_COMPILE_AHEAD: expected 0 .off. or 1"):
        compile_ahead.start("air")
