"""The band search's recovery kernels compiled in a second process on a machine's first run.

A job that computes guidance bands compiles its numba kernels one after the other, in the order it
first calls them: the detectors, the regular band search, then the recovery search and the
level-out samples (about 40 s of one core on the 2-core reference machine, ``bench/first_run.py``).
When numba's cache does not hold the recovery search yet, :func:`start` runs this module as a
helper process that compiles those last kernels first, from one canned encounter in violation,
while the job compiles the rest; both write numba's cache (each entry replaced atomically), and
the job loads whatever the helper has finished by the time it calls it (numba looks in its cache
before it compiles a new signature).  What the helper builds is what the job would have built:
the kernels' types do not depend on the parameter values, and the result files are the same
bytes.  The helper prints nothing, writes nothing else and ends with the job.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from config.errors import UserError
from config.resolvers import models as resolver_models
from models.air.bands.solver import BandsSolver
from models.air.bands.volumes import row
from models.air.wellclear.dwc import WCVThresholds
from pipeline.replay.inputs import load_bands

KINDS = ("air", "safety")  # the job kinds that compute bands with recovery
_MARK = "search.recovery-"  # the file-name prefix of the recovery search's cache index (in its bands_* folder)


def cold(cache_dir: str | None = None) -> bool:
    """numba's cache holds no build of the recovery search (``$NUMBA_CACHE_DIR``, set by ``models``)."""
    folder = cache_dir or os.environ.get("NUMBA_CACHE_DIR")
    if not folder:
        return False  # numba's own __pycache__ placement: nothing to share reliably
    root = Path(folder)
    return not any(
        p.name.startswith(_MARK) and p.parent.name.startswith("bands_") and p.suffix == ".nbi"
        for p in root.rglob("*.nbi")
    )


def start(kind: str) -> subprocess.Popen | None:
    """The helper process for a job of ``kind`` when the cache is cold (else None); it exits by
    itself, and at the latest when the job does."""
    import models  # noqa: F401  the versioned numba cache folder, set in the environment

    switch = os.environ.get("DAA_COMPILE_AHEAD", "1")
    if switch not in ("0", "1"):
        raise UserError(f"DAA_COMPILE_AHEAD: expected 0 (off) or 1 (on, the default), got {switch!r}")
    if kind not in KINDS or switch == "0" or not cold():
        return None
    return subprocess.Popen(
        [sys.executable, "-m", "pipeline.compile_ahead", str(os.getpid())],
        cwd=Path(__file__).resolve().parent.parent,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )


def build() -> None:
    """The altitude dimension's level-out samples and recovery search (one compiled search serves
    every dimension), for a canned head-on pair 1500 m apart at the same altitude: the level-out
    samples need nothing the job compiles first, so by the time the recovery search reaches the
    detectors the job has written most of them (measured: this order beat recovery first)."""
    import numpy as np  # lazy: start-up (numpy about 0.1 s to import), only this path needs it

    solver = BandsSolver(resolver_models.bands_params_of(load_bands(), kinematic=True))
    own = np.array([0.0, 0.0, 3000.0, 0.0, 128.0, 0.0])
    si, vi = np.array([[0.0, 1500.0, 3000.0]]), np.array([[0.0, -128.0, 0.0]])
    params = np.array([row(WCVThresholds(1219.2, 137.16, 35.0, 0.0, 55.0, 75.0))], dtype=float)
    T = np.array([solver.prm.lookahead], dtype=float)
    solver.dims["alt"].recovery(own, si, vi, params, T)


if __name__ == "__main__":
    from pipeline.parent_watch import exit_with_parent

    job = int(sys.argv[1])
    exit_with_parent(job)  # watches from here on; a job already gone is caught below
    if os.getppid() != job:
        raise SystemExit(0)
    build()
