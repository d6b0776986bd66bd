"""Sweeps on another launcher: submitit_local (hydra-submitit-launcher) runs a two-job sweep into the same
tables, results and sweep summary as Hydra's basic launcher."""

import json
import os
import subprocess
import sys

import pytest

from tests.conftest import ROOT

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

JOBS = ("0_case1_head_on", "1_case2_acute")


def _sweep(tmp_path, name, *extra):
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / f"cache_{name}")}
    out = tmp_path / name
    proc = subprocess.run(
        [
            sys.executable,
            str(ROOT / "run.py"),
            "-m",
            "scenario=case1_head_on,case2_acute",
            "plot.enabled=false",
            f"hydra.sweep.dir={out}",
            *extra,
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out


def test_submitit_local_sweep_equals_the_basic_launcher(tmp_path):
    basic = _sweep(tmp_path, "basic")
    local = _sweep(tmp_path, "submitit", "hydra/launcher=submitit_local")
    assert (local / ".submitit").is_dir()  # the jobs really went through submitit
    for job in JOBS:
        a = json.loads((basic / job / "manifest.json").read_text())["files"]
        b = json.loads((local / job / "manifest.json").read_text())["files"]
        assert a == b and any(k.startswith("tables/") for k in a)
    assert (basic / "sweep_summary.csv").read_text() == (local / "sweep_summary.csv").read_text()


def test_joblib_jobs_keep_whole_job_pickles(tmp_path):
    """Every job of a joblib sweep has a loadable .hydra/config.pickle and job_return.pickle, and
    Hydra's --experimental-rerun runs the job again from it."""
    import pickle

    out = _sweep(tmp_path, "joblib", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2")
    for job in JOBS:
        cfg = pickle.loads((out / job / ".hydra" / "config.pickle").read_bytes())
        assert cfg.scenario.name == job.split("_", 1)[1]
        ret = pickle.loads((out / job / ".hydra" / "job_return.pickle").read_bytes())
        assert ret.cfg.scenario.name == cfg.scenario.name
        assert not list((out / job / ".hydra").glob(".*.tmp"))
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache_joblib")}
    rerun = subprocess.run(
        [sys.executable, str(ROOT / "run.py"), "--experimental-rerun", str(out / JOBS[0] / ".hydra" / "config.pickle")],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert rerun.returncode == 0, rerun.stderr[-2000:]


def _children(pid: int) -> set[int]:
    """The processes whose parent is ``pid`` (from /proc)."""
    out = set()
    for stat in os.listdir("/proc"):
        if stat.isdigit():
            try:
                fields = open(f"/proc/{stat}/stat").read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.add(int(stat))
    return out


def _cmdline(pid: int) -> str:
    try:
        return open(f"/proc/{pid}/cmdline").read().replace("\0", " ")[:160]
    except OSError:
        return "?"


def _alive(pid: int) -> bool:
    try:
        return open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_kill_9_of_a_joblib_sweep_leaves_no_worker_and_no_shared_memory(tmp_path):
    """Workers watch the process that started them from the moment they are started (not only once
    they run a job): ``kill -9`` of the sweep's driver leaves none of them alive a few seconds later
    (an idle one used to linger for minutes), and nothing new in /dev/shm."""
    import signal
    import time

    shm = set(os.listdir("/dev/shm")) if os.path.isdir("/dev/shm") else set()
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache")}
    sweep = tmp_path / "sweep"
    proc = subprocess.Popen(
        # three workers for two jobs: one worker is idle (preloaded, no job) when the driver is killed
        [sys.executable, str(ROOT / "run.py"), "-m", "hydra/launcher=joblib", "hydra.launcher.n_jobs=3"]
        + ["solver=daidalus_bands", "cache.enabled=false", "plot.enabled=false", "vehicle.max_bank_deg=15,20"]
        + [f"hydra.sweep.dir={sweep}"],
        cwd=tmp_path,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    t0 = time.monotonic()
    while not any(sweep.glob("*/config_resolved.yaml")) and proc.poll() is None and time.monotonic() - t0 < 300:
        time.sleep(0.1)
    workers = {c for c in _children(proc.pid) for c in {c} | _children(c)}
    assert proc.poll() is None and workers, "the sweep ended before its workers could be seen"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    t1 = time.monotonic()
    while any(_alive(w) for w in workers) and time.monotonic() - t1 < 10:
        time.sleep(0.1)
    left = {w: _cmdline(w) for w in workers if _alive(w)}
    for w in left:  # do not leave them to the next test
        os.kill(w, signal.SIGKILL)
    assert not left, f"{len(left)} of {len(workers)} worker processes alive 10 s after kill -9: {left}"
    new = {n for n in (os.listdir("/dev/shm") if os.path.isdir("/dev/shm") else ()) if "loky" in n} - shm
    assert not new, sorted(new)
