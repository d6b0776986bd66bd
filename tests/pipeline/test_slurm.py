"""experiment=safety_uncor on a real SLURM cluster: a one-node cluster started on this machine
(scripts/slurm-local.sh: slurmctld, slurmd, munge, slurmdbd over MariaDB), a two-batch sweep under
``hydra/launcher=submitit_slurm``, the same aggregate as the basic launcher's.

Skipped where the daemons are not installed or the tests do not run as root, unless
``DAA_SLURM=required`` (CI installs them and sets it): then a missing cluster is a failure."""

import json
import os
import shutil
import subprocess
import sys

import pytest

from tests.conftest import ROOT
from tests.pipeline.test_safety_experiment import SMALL

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

SCRIPT = ROOT / "scripts" / "slurm-local.sh"


@pytest.fixture(scope="module")
def slurm(tmp_path_factory):
    missing = [c for c in ("slurmctld", "slurmd", "munged", "sbatch") if shutil.which(c) is None]
    why = f"SLURM daemons not installed ({', '.join(missing)}; scripts/slurm-local.sh install)" if missing else ""
    if not why and os.geteuid() != 0:
        why = "the local SLURM cluster needs root"
    if why:
        if os.environ.get("DAA_SLURM") == "required":
            pytest.fail(why)
        pytest.skip(why)
    d = tmp_path_factory.mktemp("slurm")
    env = {**os.environ, "SLURM_LOCAL_PORT": str(20000 + os.getpid() % 2000 * 4)}
    done = subprocess.run(["bash", str(SCRIPT), "start", str(d)], capture_output=True, text=True, env=env, timeout=180)
    try:
        assert done.returncode == 0, done.stderr[-2000:]
        yield {**os.environ, "SLURM_CONF": str(d / "slurm.conf")}
    finally:
        subprocess.run(["bash", str(SCRIPT), "stop", str(d)], capture_output=True, timeout=120)


def _sweep(tmp_path, env, name, *overrides):
    sweep = tmp_path / name
    done = subprocess.run(
        [sys.executable, str(ROOT / "run.py"), "-m", "experiment=safety_uncor", f"hydra.sweep.dir={sweep}"]
        + [*SMALL, "scenario.n_batches=2", *overrides],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={**env, "PIPELINE_CACHE_DIR": str(tmp_path / f"cache_{name}")},
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return sweep, done


def test_a_two_batch_sweep_on_slurm_gives_the_basic_launchers_aggregate(slurm, tmp_path):
    basic, _ = _sweep(tmp_path, dict(os.environ), "basic")
    on_slurm, done = _sweep(tmp_path, slurm, "slurm", "hydra/launcher=submitit_slurm", "hydra.launcher.timeout_min=10")
    assert "sacct" not in done.stderr  # accounting answers: no "bypassing sacct error" warnings
    assert (on_slurm / ".submitit").is_dir()  # the jobs went through sbatch
    for name in ("safety_metrics.csv", "safety_weight_check.csv", "safety_alerting.csv"):
        assert (on_slurm / name).read_bytes() == (basic / name).read_bytes(), name
    for job in ("0_safety_uncor", "1_safety_uncor"):
        a, b = (json.loads((s / job / "manifest.json").read_text()) for s in (basic, on_slurm))
        assert a["files"] == b["files"]
    accounted = subprocess.run(
        ["sacct", "-n", "-X", "-o", "State", "--parsable2"], env=slurm, capture_output=True, text=True
    )
    assert accounted.stdout.split().count("COMPLETED") >= 2
