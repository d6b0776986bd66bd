"""Shared test helpers: DWC thresholds as DAIDALUS ships them, config composition, traffic."""

from models import units as u
from models.air.wellclear.dwc import Alerter, WCVThresholds

D = 0.66 * u.NMI
PHASE_I = Alerter(
    levels=(
        WCVThresholds(D, 700 * u.FT, 35.0, 0.0, 55.0, 75.0, "NONE"),
        WCVThresholds(D, 450 * u.FT, 35.0, 0.0, 55.0, 75.0, "MID"),
        WCVThresholds(D, 450 * u.FT, 35.0, 0.0, 25.0, 55.0, "NEAR"),
    ),
    lookahead=180.0,
)


def compose_config(*overrides):
    """Compose conf/config.yaml with overrides and build the typed, validated config."""
    from pipeline import app
    from pipeline.compose import compose_raw

    return app.to_schema(compose_raw(overrides))


def air_inputs(cfg):
    """(plan, performance, detector parameters) in SI, as the air chain builds them."""
    from config.air import models as air_models

    return (
        air_models.plan_of(cfg.scenario),
        air_models.performance_of(cfg.vehicle),
        air_models.detector_of(cfg.detector),
    )


def air_run(cfg):
    """(simulation, detection) of an air config, without the cache."""
    from stages.air import detect, simulate

    plan, perf, det = air_inputs(cfg)
    sim = simulate.run(plan, perf)
    return sim, detect.run(sim, det)


def traffic(n, density_nmi2=100.0, seed=0, climbing=0.2):
    from models.air.traffic.generator import random_traffic

    return random_traffic(n, density_nmi2, seed, climbing)


def run_pipeline(tmp_path_factory, name, *overrides, keep_cache=False):
    """Run one composed config into a fresh dir with its own cache (``keep_cache``: the
    current ``PIPELINE_CACHE_DIR``); (run_dir, manifest dict)."""
    import json
    import os

    from pipeline import run as pipeline_run

    d = tmp_path_factory.mktemp(name)
    old = os.environ.get("PIPELINE_CACHE_DIR")
    if not keep_cache:
        os.environ["PIPELINE_CACHE_DIR"] = str(d / "cache")
    try:
        manifest = pipeline_run.run(compose_config(*overrides), d / "run")
    finally:
        if old is None:
            os.environ.pop("PIPELINE_CACHE_DIR", None)
        else:
            os.environ["PIPELINE_CACHE_DIR"] = old
    return d / "run", json.loads(manifest.read_text())


def run_cli_here(tmp_path, *overrides):
    """``run.py``'s command line run in this process (no interpreter start-up, no second import of the
    project): ``cli()`` with ``sys.argv`` set as ``python run.py [--flag value] hydra.run.dir=TMP/run
    overrides...`` in ``tmp_path`` with its own cache; its stdout, stderr and exit status captured as a
    :class:`subprocess.CompletedProcess`, and what it changes in this process (signal handlers, the
    environment, the working folder, the root logger, Hydra's global state) put back.  (completed
    process, run dir).  For what a run writes or refuses; :func:`run_cli` for what needs a process of
    its own (signals, exit of a sweep's workers, a second run's determinism)."""
    import contextlib
    import io
    import logging
    import os
    import runpy
    import signal
    import subprocess
    import sys

    from hydra.core.global_hydra import GlobalHydra

    from tests.conftest import ROOT

    out = tmp_path / "run"
    flags = list(overrides[:2]) if overrides and overrides[0].startswith("--") else []
    argv = [str(ROOT / "run.py"), *flags, f"hydra.run.dir={out}", *overrides[len(flags) :]]
    saved_env, saved_argv, saved_cwd = dict(os.environ), sys.argv, os.getcwd()
    saved_signals = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    root = logging.getLogger()
    saved_log = (root.level, list(root.handlers))
    stdout, stderr, code = io.StringIO(), io.StringIO(), 0
    os.environ["PIPELINE_CACHE_DIR"] = str(tmp_path / "cache")
    os.environ.pop("HYDRA_FULL_ERROR", None)
    os.chdir(tmp_path)
    sys.argv = argv
    try:
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            try:
                runpy.run_path(str(ROOT / "run.py"), run_name="__main__")
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        sys.argv = saved_argv
        os.chdir(saved_cwd)
        os.environ.clear()
        os.environ.update(saved_env)
        for s, h in saved_signals.items():
            signal.signal(s, h)
        root.setLevel(saved_log[0])
        root.handlers[:] = saved_log[1]
        GlobalHydra.instance().clear()
    return subprocess.CompletedProcess(argv, code, stdout.getvalue(), stderr.getvalue()), out


def run_cli(tmp_path, *overrides):
    """``python run.py [--flag value] hydra.run.dir=TMP/run overrides...`` in ``tmp_path`` with its own
    cache; (completed process, run dir)."""
    import os
    import subprocess
    import sys

    from tests.conftest import ROOT

    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache")}
    env.pop("HYDRA_FULL_ERROR", None)
    out = tmp_path / "run"
    flags = list(overrides[:2]) if overrides and overrides[0].startswith("--") else []
    rest = list(overrides[len(flags) :])
    return subprocess.run(
        [sys.executable, str(ROOT / "run.py"), *flags, f"hydra.run.dir={out}", *rest],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=300,
    ), out
