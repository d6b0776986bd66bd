"""Reliability: run dirs never shared, runs reproducible from their snapshot, bad values refused.

Each case of the reliability table (docs/results/reliability.md) is here: before, these ran silently or ended in a
traceback; now they give one line naming the field (exit 2, no run dir) or a correct run.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT, SHARED
from tests.helpers import run_cli, run_cli_here

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

IMAZU = SHARED / "oracle" / "maritime" / "imazu" / "imazu_cases_1_11.csv"

REFUSED = [
    (["scenario=ship_head_on", "scenario.own.heading_deg=nan"], ["scenario.own.heading_deg", "finite"]),
    (["scenario=ship_head_on", "scenario.targets.0.x_m=inf"], ["scenario.targets[0].x_m", "finite"]),
    (["scenario=ship_head_on", "detector.accel_sd_mps2=nan"], ["detector.accel_sd_mps2", "finite"]),
    (["scenario=ship_head_on", "scenario.seed=-1"], ["scenario.seed", ">= 0"]),
    (["scenario=ship_head_on", "solver.tol=-1"], ["solver.tol", "positive"]),
    (["scenario=ship_head_on", "solver.max_iter=0"], ["solver.max_iter"]),
    (["scenario=ship_head_on", "detector.clutter_density=-0.01"], ["detector.clutter_density", ">= 0"]),
    (["scenario=ship_head_on", "detector.gate_gamma=-1"], ["detector.gate_gamma", "positive"]),
    (["scenario=ship_head_on", "detector.validation.runs=0"], ["detector.validation.runs"]),
    (
        ["experiment=groundrisk_daejeon", "scenario.monte_carlo.kernel_half_width_m=-5"],
        ["scenario.monte_carlo.kernel_half_width_m", "positive"],
    ),
    (["experiment=groundrisk_daejeon", "scenario.crs=EPSG:99999"], ["scenario.crs", "EPSG:99999"]),
    (["experiment=groundrisk_daejeon", "vehicle.vs_mean_mps=nan"], ["vehicle.vs_mean_mps", "finite"]),
    (["experiment=groundrisk_daejeon", "scenario.monte_carlo.seed=-1"], ["scenario.monte_carlo.seed", ">= 0"]),
    (["experiment=groundrisk_daejeon", "scenario.building.seed=-1"], ["scenario.building.seed", ">= 0"]),
    (["experiment=groundrisk_daejeon", "scenario.traffic.arterials=-3"], ["scenario.traffic.arterials"]),
    (
        ["experiment=groundrisk_daejeon", "scenario.goal.lat_deg=36.35041", "scenario.goal.lon_deg=127.38483"],
        ["scenario.goal", "away from the start"],
    ),
    (["scenario.aircraft.0.waypoints.0.tas_kt=1e6"], ["scenario.aircraft[0].waypoints[0].tas_kt", "airspeed"]),
    (["scenario.dt_s=1000"], ["scenario.dt_s", "at most 5"]),
    (["scenario.aircraft.0.waypoints.1.alt_ft=59000"], ["alt_ft", "ceiling"]),
    (["scenario.aircraft.0.waypoints.0.lat_deg=45"], ["scenario.aircraft[0].waypoints[0]", "projection"]),
    (["plot.bands_time_s=-10"], ["plot.bands_time_s"]),
    (["plot.bands_time_s=nan"], ["plot.bands_time_s", "finite"]),
    (["plot.bands_time_s=1e9"], ["plot.bands_time_s"]),
    (["plot.dpi=0"], ["plot.dpi"]),
    # Hydra configures logging after making the run dir: a bad level left a traceback and the dir
    (["hydra.job_logging.root.level=NOTALEVEL"], ["hydra.job_logging.root.level", "logging level"]),
]


@pytest.mark.parametrize("overrides,words", REFUSED, ids=[" ".join(r[0])[-48:] for r in REFUSED])
def test_unchecked_values_are_refused(tmp_path, overrides, words):
    proc, out = run_cli_here(tmp_path, *overrides)
    err = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: ")]
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert len(err) == 1 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    for w in words:
        assert w in err[0], (w, err[0])
    assert not out.exists()


def test_imazu_file_with_infinite_speed_is_refused(tmp_path):
    if not IMAZU.is_file():
        pytest.skip("shared/oracle not present beside the checkout")
    lines = IMAZU.read_text().splitlines()
    col = lines[0].split(",").index("speed_kn")
    cells = lines[1].split(",")
    cells[col] = "inf"
    lines[1] = ",".join(cells)
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join(lines) + "\n")
    case = lines[1].split(",")[lines[0].split(",").index("case")]
    proc, out = run_cli_here(tmp_path, "scenario=imazu", f"scenario.file={bad}", f"scenario.case={case}")
    assert proc.returncode == 2 and "scenario.file" in proc.stderr and "finite" in proc.stderr, proc.stderr[-1500:]
    assert not out.exists()


def test_runs_started_together_keep_their_own_dirs(tmp_path):
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache"), "MPLBACKEND": "Agg"}
    procs = [
        subprocess.Popen(
            [sys.executable, str(ROOT / "run.py"), f"vehicle.max_bank_deg={b}", "plot.enabled=false"],
            cwd=tmp_path,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for b in (10, 20, 30)
    ]
    outs = [p.communicate(timeout=300) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1][-500:] for o in outs]
    manifests = [next(ln.split(": ", 1)[1] for ln in o[0].splitlines() if ln.startswith("manifest: ")) for o in outs]
    assert len(set(manifests)) == 3
    for m, bank in zip(manifests, (10, 20, 30)):
        run_dir = Path(m).parent
        assert f"max_bank_deg: {bank}" in (run_dir / ".hydra" / "config.yaml").read_text()
        assert f"max_bank_deg: {bank}" in (run_dir / "config_resolved.yaml").read_text()


def test_a_run_dir_in_use_is_refused(tmp_path):
    busy = tmp_path / "run"
    busy.mkdir()
    (busy / ".run.lock").write_text(str(os.getpid()))  # this test process is alive
    (busy / ".hydra").mkdir()
    (busy / ".hydra" / "config.yaml").write_text("scenario: {name: case2_acute}\n")  # the live run's snapshot
    proc, _ = run_cli(tmp_path, "scenario=case3_obtuse", "plot.enabled=false")
    assert proc.returncode == 2 and "being written by process" in proc.stderr, proc.stderr[-1500:]
    assert not (busy / "manifest.json").exists()
    # refused before Hydra wrote its snapshot: the live run's files are untouched
    assert (busy / ".hydra" / "config.yaml").read_text() == "scenario: {name: case2_acute}\n"
    assert sorted(p.name for p in busy.rglob("*")) == [".hydra", ".run.lock", "config.yaml"]


def _rerun(tmp_path, run_dir, out: str):
    """``python -m pipeline.rerun RUN_DIR --out TMP/out`` with a cache of its own."""
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "fresh_cache"), "MPLBACKEND": "Agg"}
    cmd = [sys.executable, "-m", "pipeline.rerun", str(run_dir), "--out", str(tmp_path / out)]
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)


@pytest.mark.parametrize(
    "overrides",
    [
        ["plot.enabled=false"],
        ["scenario=ship_head_on", "plot.enabled=false", "detector.validation.runs=3"],
        ["experiment=groundrisk_daejeon", "plot.enabled=false", "scenario.monte_carlo.samples=20000"],
    ],
    ids=["air", "sea", "ground"],
)
def test_rerun_from_the_snapshot_reproduces_the_manifest(tmp_path, overrides):
    proc, run_dir = run_cli(tmp_path, *overrides)
    assert proc.returncode == 0, proc.stderr[-1500:]
    rr = _rerun(tmp_path, run_dir, "again")
    assert rr.returncode == 0 and rr.stdout.startswith("identical"), rr.stdout + rr.stderr[-1500:]
    log = json.loads((tmp_path / "again" / "run_log.json").read_text())
    assert {s["cache"] for s in log["stages"]} == {"computed"}  # recomputed, not served from the first run
    if overrides == ["plot.enabled=false"]:  # a truncated manifest: one line at once, nothing rerun
        manifest = run_dir / "manifest.json"
        manifest.write_text(manifest.read_text()[:300])
        bad = _rerun(tmp_path, run_dir, "third")
        errors = [ln for ln in bad.stderr.splitlines() if ln.startswith("error:")]
        assert bad.returncode == 2 and len(errors) == 1 and "manifest.json" in errors[0], bad.stderr[-1500:]
        assert "Traceback" not in bad.stderr and not (tmp_path / "third").exists()


# --------------------------------------------------------------------------
# Ctrl-C and faults of the file system


def _start(tmp_path, *args):
    """``run.py ARGS`` in its own process group, as a terminal starts it (Ctrl-C reaches the group)."""
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache"), "MPLBACKEND": "Agg"}
    env.pop("HYDRA_FULL_ERROR", None)
    return subprocess.Popen(
        [sys.executable, str(ROOT / "run.py"), *args],
        cwd=tmp_path,
        env=env,
        text=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,
    )


def _ctrl_c_when(proc, ready, timeout=120, sig=None):
    import signal
    import time

    sig = signal.SIGINT if sig is None else sig
    t0 = time.monotonic()
    while not ready() and proc.poll() is None and time.monotonic() - t0 < timeout:
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before it could be interrupted"
    os.killpg(proc.pid, sig)
    t1 = time.monotonic()
    out, err = proc.communicate(timeout=60)
    return out, err, time.monotonic() - t1


def _assert_stopped(proc, err, waited, run, code, signal_name):
    """Stopped within 10 s of the signal with its status, one ``error: interrupted (SIGNAL)`` line and no
    traceback; ``run`` marked incomplete (``error.txt`` naming the signal), without manifest or lock."""
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("[")]
    assert proc.returncode == code and waited < 10, err[-2000:]
    assert len(lines) == 1 and lines[0].startswith(f"error: interrupted ({signal_name})") and "Traceback" not in err, (
        err
    )
    assert (run / "error.txt").read_text().startswith(f"interrupted ({signal_name})")
    assert not (run / "manifest.json").exists() and not (run / ".run.lock").exists()


def test_ctrl_c_stops_a_run_with_one_line_and_marks_it_incomplete(tmp_path):
    run = tmp_path / "run"
    proc = _start(tmp_path, f"hydra.run.dir={run}", "solver=daidalus_bands", "cache.enabled=false")
    out, err, waited = _ctrl_c_when(proc, lambda: (run / "config_resolved.yaml").is_file())
    _assert_stopped(proc, err, waited, run, 130, "SIGINT")


def test_sigterm_stops_a_run_as_ctrl_c_does_with_status_143(tmp_path):
    """What SLURM sends first: one line, exit 143, the run dir marked incomplete and unlocked."""
    import signal

    run = tmp_path / "run"
    proc = _start(tmp_path, f"hydra.run.dir={run}", "solver=daidalus_bands", "cache.enabled=false")
    out, err, waited = _ctrl_c_when(proc, lambda: (run / "config_resolved.yaml").is_file(), sig=signal.SIGTERM)
    _assert_stopped(proc, err, waited, run, 143, "SIGTERM")


def test_ctrl_c_stops_the_nmpc_loop_that_casadi_runs(tmp_path):
    """CasADi's solver polls Python's signals and turned Ctrl-C into a failed solve: the ship run went
    on to the end (exit 0).  Held during the solve, the signal now stops it between two control steps."""
    import time

    run = tmp_path / "run"
    proc = _start(tmp_path, f"hydra.run.dir={run}", "scenario=ship_head_on", "cache.enabled=false")
    t_cfg = []

    def in_the_loop():  # the loop starts about a second after the config is written; it runs for several
        if not t_cfg and (run / "config_resolved.yaml").is_file():
            t_cfg.append(time.monotonic())
        return bool(t_cfg) and time.monotonic() - t_cfg[0] > 3.0

    out, err, waited = _ctrl_c_when(proc, in_the_loop)
    _assert_stopped(proc, err, waited, run, 130, "SIGINT")


def test_ctrl_c_stops_a_rerun_with_one_line_and_marks_it_incomplete(tmp_path):
    """``python -m pipeline.rerun`` stopped by Ctrl-C: one line (it was a traceback), status 130, the
    rerun's folder marked incomplete."""
    proc, run = run_cli(tmp_path, "solver=daidalus_bands", "plot.enabled=false")
    assert proc.returncode == 0, proc.stderr[-1500:]
    out = tmp_path / "again"
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "fresh_cache"), "MPLBACKEND": "Agg"}
    rerun = subprocess.Popen(
        [sys.executable, "-m", "pipeline.rerun", str(run), "--out", str(out)],
        cwd=ROOT,
        env=env,
        text=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,
    )
    _, err, waited = _ctrl_c_when(rerun, lambda: (out / "config_resolved.yaml").is_file())
    _assert_stopped(rerun, err, waited, out, 130, "SIGINT")


def test_ctrl_c_stops_a_sweep_and_still_writes_its_summary(tmp_path):
    import pandas as pd

    sweep = tmp_path / "sweep"
    proc = _start(
        tmp_path,
        "-m",
        f"hydra.sweep.dir={sweep}",
        "solver=daidalus_bands",
        "cache.enabled=false",
        "plot.enabled=false",
        "vehicle.max_bank_deg=15,20,25",
    )
    out, err, waited = _ctrl_c_when(proc, lambda: any(sweep.glob("*/config_resolved.yaml")))
    assert proc.returncode == 130 and waited < 10, err[-2000:]
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("[")]
    assert len(lines) == 1 and "sweep jobs finished" in lines[0] and "Traceback" not in err, err
    summary = pd.read_csv(sweep / "sweep_summary.csv")
    assert len(summary) == 3 and set(summary.status) <= {"ok", "interrupted", "not started"}
    assert (summary.status != "ok").any()
    assert sorted(summary["vehicle.max_bank_deg"].astype(str)) == ["15", "20", "25"]
    for run in sweep.iterdir():
        if run.is_dir() and not (run / "manifest.json").is_file():
            assert (run / "error.txt").read_text().startswith("interrupted")


def test_sigterm_stops_a_joblib_sweep_and_its_jobs_lose_their_locks(tmp_path):
    """SIGTERM to a sweep on the joblib launcher: status 143, the summary, and no ``.run.lock`` left in
    the jobs that were in flight (they stayed, so a rerun into the dir had to wait for a dead pid)."""
    import signal

    sweep = tmp_path / "sweep"
    proc = _start(
        tmp_path,
        "-m",
        "hydra/launcher=joblib",
        "hydra.launcher.n_jobs=2",
        f"hydra.sweep.dir={sweep}",
        "solver=daidalus_bands",
        "cache.enabled=false",
        "plot.enabled=false",
        "vehicle.max_bank_deg=15,20,25,30",
    )
    out, err, waited = _ctrl_c_when(proc, lambda: any(sweep.glob("*/.run.lock")), sig=signal.SIGTERM)
    assert proc.returncode == 143 and waited < 20, err[-2000:]
    assert (sweep / "sweep_summary.csv").is_file()
    assert not list(sweep.glob("*/.run.lock")), list(sweep.glob("*/.run.lock"))


def test_a_run_dir_that_cannot_be_made_is_one_line(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder\n")
    proc, _ = run_cli(tmp_path, f"hydra.run.dir={blocker / 'run'}", "plot.enabled=false")
    err = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: ")]
    assert proc.returncode == 2 and len(err) == 1 and "Traceback" not in proc.stderr, proc.stderr[-1500:]
    assert "hydra.run.dir" in err[0]


@pytest.mark.parametrize("code", ["ENOSPC", "EROFS"])
def test_a_full_or_read_only_run_dir_during_a_run_is_one_line(tmp_path, monkeypatch, capsys, code):
    import errno

    from pipeline import app

    run = tmp_path / "run"
    monkeypatch.setattr(app, "_run_dir", lambda: run)
    monkeypatch.setattr(app, "_multirun", lambda: False)

    def disk_fault(cfg, run_dir):
        (run_dir / "results").mkdir(parents=True)
        raise OSError(getattr(errno, code), os.strerror(getattr(errno, code)), str(run_dir / "results" / "x.csv"))

    monkeypatch.setattr(app, "_execute", disk_fault)
    with pytest.raises(SystemExit) as exit_:
        app.execute(None)
    err = capsys.readouterr().err.strip().splitlines()
    assert exit_.value.code == 2 and len(err) == 1 and err[0].startswith("error: hydra.run.dir: cannot write")
    assert not (run / ".run.lock").exists()


def test_a_sweep_dir_in_use_is_refused_before_any_job_writes(tmp_path):
    """A second sweep into a live sweep dir (its lock held by a live process) stops with one line;
    the live sweep's job dirs are untouched (no other .hydra snapshot written into them)."""

    live = tmp_path / "sweep"
    job = live / "0_case1_head_on"
    (job / ".hydra").mkdir(parents=True)
    (job / ".hydra" / "overrides.yaml").write_text("- plot.dpi=80\n")
    (live / ".sweep.lock").write_text(str(os.getpid()))  # this test process is alive
    proc, errors = _two_job_sweep(tmp_path, live)
    assert proc.returncode == 2 and len(errors) == 1 and "hydra.sweep.dir" in errors[0], proc.stderr[-1500:]
    assert (job / ".hydra" / "overrides.yaml").read_text() == "- plot.dpi=80\n"
    assert sorted(p.name for p in live.iterdir()) == [".sweep.lock", "0_case1_head_on"]


@pytest.mark.parametrize(
    "overrides,field",
    [
        (["hydra.sweep.subdir=same"], "hydra.sweep.subdir"),  # both jobs into one folder
        (["hydra.sweep.subdir=../x_${hydra.job.num}"], "outside the sweep folder"),  # jobs beside the sweep
        (["hydra.sweep.subdir=/tmp/abs_${hydra.job.num}"], "outside the sweep folder"),
        (["hydra/launcher=joblib", "hydra.launcher.n_jobs=1000"], "hydra.launcher.n_jobs"),
        (["hydra/launcher=joblib", "hydra.launcher.n_jobs=0"], "hydra.launcher.n_jobs"),
    ],
)
def test_a_sweep_that_cannot_run_as_asked_stops_before_any_job(tmp_path, overrides, field):
    """Two jobs into one folder, jobs outside the sweep folder (a ``../`` or absolute subdir wrote beside
    it, the study then failed and the status was 0), a launcher asked for 0 or 1000 workers: one line,
    exit 2, no job folder."""
    sweep = tmp_path / "sweep"
    proc, errors = _two_job_sweep(tmp_path, sweep, *overrides)
    assert proc.returncode == 2 and len(errors) == 1 and field in errors[0], proc.stderr[-1500:]
    assert "Traceback" not in proc.stderr
    assert not sweep.exists() or not any(p.name.endswith("head_on") or p.name == "same" for p in sweep.iterdir())


def test_a_sweep_that_names_one_job_twice_stops_before_any_job(tmp_path):
    """``scenario.batch=0,0``: both jobs ran and the study then said "has a batch twice", exit 0."""
    import subprocess
    import sys

    from tests.conftest import ROOT

    sweep = tmp_path / "sweep"
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache")}
    cmd = [sys.executable, str(ROOT / "run.py"), "-m", "scenario=safety_uncor", "scenario.batch=0,0"]
    proc = subprocess.run(
        cmd + [f"hydra.sweep.dir={sweep}"], capture_output=True, text=True, cwd=tmp_path, env=env, timeout=600
    )
    errors = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert proc.returncode == 2 and len(errors) == 1 and "the same job" in errors[0], proc.stderr[-1500:]
    assert not sweep.exists()


def test_a_study_that_refuses_its_sweep_makes_the_sweep_fail(tmp_path, capsys):
    """The safety study at the end of a sweep refusing it (here: a sweep dir with no finished job) used to
    print its line and leave the exit status 0."""
    from types import SimpleNamespace

    from pipeline import aggregate
    from pipeline.studies.safety import SafetyReport

    (tmp_path / "0_safety_uncor").mkdir()
    aggregate.FAILED_STUDIES.clear()
    SafetyReport().on_multirun_end(SimpleNamespace(hydra=SimpleNamespace(sweep=SimpleNamespace(dir=str(tmp_path)))))
    assert aggregate.FAILED_STUDIES == ["safety"]
    assert "error" in capsys.readouterr().err
    aggregate.FAILED_STUDIES.clear()


def _two_job_sweep(tmp_path, sweep, *overrides):
    """``run.py -m plot.dpi=90,100`` into ``sweep`` with ``overrides``: (the process, its error lines)."""
    import subprocess
    import sys

    from tests.conftest import ROOT

    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache")}
    proc = subprocess.run(
        [
            sys.executable,
            str(ROOT / "run.py"),
            "-m",
            "plot.dpi=90,100",
            f"hydra.sweep.dir={sweep}",
            "plot.enabled=false",
        ]
        + list(overrides),
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=600,
    )
    return proc, [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]


def _rows(text):
    import re

    out = {}
    for line in text.splitlines():
        if line.startswith("| `"):
            cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)[1:-1]]
            out[(cells[0].strip("`"), cells[1].strip("`"))] = (cells[2], cells[3])
    return out


def test_the_reliability_page_lists_every_refused_case_of_the_tests():
    """docs/results/generated/reliability_cases.md (scripts/reliability_cases.py, included in the
    reliability page) holds exactly the cases of the tests' tables, each with a non-zero exit and a
    line holding the words its test expects: a case added, removed or reworded fails here until the
    page is written again."""
    from pathlib import Path

    from scripts import reliability_cases as rc

    rows = _rows(rc.OUT.read_text())
    expected = {(Path(src).name, rc.case_key(o)): words for src, table in rc.tables().items() for o, words in table}
    assert set(rows) == set(expected), "run: python scripts/reliability_cases.py"
    for key, words in expected.items():
        code, line = rows[key]
        assert code != "0" and line.startswith("error: "), (key, code, line)
        for w in words:
            assert w.replace("{user_conf}", "TMP") in line, (key, w, line)
    broken = dict(rows)
    broken[next(iter(broken))] = ("2", "error: something else")  # the check can fail: a line without its words
    key = next(iter(broken))
    assert not all(w in broken[key][1] for w in expected[key])


def test_the_reliability_page_lists_every_hostile_input_test():
    """docs/results/generated/reliability_tests.md holds exactly the hostile-input tests of the listed
    files with their docstrings: a test added or its docstring changed fails here until the page is
    written again (python scripts/reliability_cases.py --tests-only)."""
    from scripts import reliability_cases as rc

    assert rc.TESTS_OUT.read_text() == rc.tests_table(), "run: python scripts/reliability_cases.py --tests-only"
    names = {name for _, name, _ in rc.hostile_tests()}
    assert "test_an_output_that_is_not_a_regular_file_is_left_untouched" in names
    assert "test_a_cache_key_others_could_read_or_that_cannot_be_used_is_refused_naming_it" in names
