"""Collect per-run result tables of a sweep into one table.

    python -m pipeline.aggregate SWEEP_DIR [--table results/ship_encounter_metrics.csv]

Every run dir below SWEEP_DIR that has a manifest contributes its rows; a
run dir without one (failed or unfinished) becomes a row with its error.
The summary is written atomically next to the runs.
"""

from __future__ import annotations

import argparse
import sys
import threading
from pathlib import Path

import pandas as pd
from hydra.experimental.callback import Callback

from config.errors import signal_of, terminate_as_interrupt
from pipeline.describe import check_job
from pipeline.run_dirs import is_interrupted_text, mark_interrupted
from pipeline.sweeper_name import TARGET
from reports import io


def job_overrides(run: Path) -> dict:
    """The job's command-line overrides (Hydra's .hydra/overrides.yaml) as columns."""
    f = run / ".hydra" / "overrides.yaml"
    if not f.is_file():
        return {}
    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it

    out = {}
    for item in OmegaConf.load(f):
        key, _, value = str(item).partition("=")
        out[key.lstrip("+~")] = value
    return out


def error_of(run: Path) -> str:
    if (run / "error.txt").is_file():
        return (run / "error.txt").read_text().strip()
    err = "no manifest (run failed or unfinished)"
    log = next(run.glob("*.log"), None)
    if log is not None:
        lines = [ln for ln in log.read_text().splitlines() if "error" in ln.lower()]
        err = lines[-1] if lines else err
    return err


def run_dirs(sweep: Path) -> list[Path]:
    return sorted(
        (p for p in sweep.iterdir() if p.is_dir() and not p.name.startswith(".")),
        key=lambda p: (len(p.name.split("_")[0]), p.name),
    )


def _status_of(run: Path) -> str:

    if (run / "manifest.json").is_file():
        return "ok"
    return "interrupted" if is_interrupted_text(error_of(run)) else "failed"


def status(sweep: Path, not_started=()) -> Path:
    """``SWEEP_DIR/sweep_summary.csv``: one row per job -- run, overrides, ok, failed or interrupted,
    the error; ``not_started``: the override lists of jobs a Ctrl-C kept from starting."""
    rows = []
    for run in run_dirs(Path(sweep)):
        state = _status_of(run)
        rows.append(
            {"run": run.name, **job_overrides(run), "status": state, "error": "" if state == "ok" else error_of(run)}
        )
    for job in not_started:
        pairs = dict(str(o).partition("=")[::2] for o in job)
        rows.append(
            {
                "run": "",
                **{k.lstrip("+~"): v for k, v in pairs.items()},
                "status": "not started",
                "error": "the sweep was interrupted first",
            }
        )
    return io.write_csv(Path(sweep) / "sweep_summary.csv", pd.DataFrame(rows))


ACTIVE_SWEEP: dict = {}  # the multirun in progress (set by SweepSummary): its dir, jobs and progress bar


def interrupted_sweep(signal_name: str = "SIGINT") -> str | None:
    """After a Ctrl-C during a multirun: mark its unfinished run dirs, write the summary with the
    jobs that never started, and say so in one phrase; None outside a multirun."""
    if not ACTIVE_SWEEP:
        return None

    sweep, jobs, progress = ACTIVE_SWEEP["dir"], ACTIVE_SWEEP["jobs"], ACTIVE_SWEEP.get("progress")
    if progress is not None:
        progress.stop()
    runs = run_dirs(sweep) if sweep.is_dir() else []
    for run in runs:
        mark_interrupted(run, signal_name)
    started = {tuple(sorted(job_overrides(run).items())) for run in runs}
    waiting = [
        job
        for job in jobs
        if tuple(sorted((str(o).partition("=")[0].lstrip("+~"), str(o).partition("=")[2]) for o in job)) not in started
    ]
    sweep.mkdir(parents=True, exist_ok=True)
    frame = pd.read_csv(status(sweep, waiting))
    done = int((frame.status == "ok").sum())
    return f"{done} of {len(jobs)} sweep jobs finished; {sweep / 'sweep_summary.csv'}"


def aggregate(sweep: Path, table: str, out_name: str | None = None) -> Path:
    sweep = Path(sweep)
    frames = []
    for run in run_dirs(sweep):
        f = run / table
        extra = {"run": run.name, **job_overrides(run)}
        if (run / "manifest.json").is_file() and f.is_file():
            frames.append(pd.read_csv(f).assign(**extra))
        else:
            frames.append(pd.DataFrame([{**extra, "error": error_of(run)}]))
    if not frames:
        raise SystemExit(f"error: {sweep}: no run dirs found")
    out = sweep / (out_name or Path(table).name)
    return io.write_csv(out, pd.concat(frames, ignore_index=True))


FAILED_JOBS = 0  # set by SweepSummary at the end of a multirun: the process exits non-zero when > 0
FAILED_STUDIES: list = []  # the end-of-sweep studies that refused the sweep: the process exits non-zero too


class SweepProgress:
    """A progress bar (tqdm, stderr, silent off a terminal) over a sweep's jobs with its ETA, under any
    launcher: a thread in the launching process counts the job folders that hold a finished run
    (``manifest.json``) or a failure (``traceback.txt``)."""

    def __init__(self, sweep: Path, n_jobs: int, every_s: float = 1.0):

        from tqdm import tqdm  # lazy: start-up (tqdm about 0.1 s to import), only this path needs it

        self.sweep, self.bar = sweep, tqdm(total=n_jobs, desc="sweep", unit="job", disable=None, leave=False)
        self.done = threading.Event()
        self.thread = threading.Thread(target=self._watch, args=(every_s,), daemon=True)
        self.thread.start()

    def _finished(self) -> int:
        if not self.sweep.is_dir():
            return 0
        return sum(
            1
            for d in self.sweep.iterdir()
            if d.is_dir() and ((d / "manifest.json").is_file() or (d / "traceback.txt").is_file())
        )

    def _watch(self, every_s):
        while not self.done.wait(every_s):
            self.bar.update(max(0, self._finished() - self.bar.n))

    def stop(self):
        self.done.set()
        self.thread.join(timeout=5)
        self.bar.update(max(0, self._finished() - self.bar.n))
        self.bar.close()


class SweepSummary(Callback):
    """Hydra callback.  Without ``table`` (``sweep_check`` in conf/config.yaml): check every job's
    config before the sweep starts (a bad value stops it with one line) and, at the end, write
    ``sweep_summary.csv`` (one row per job, a failed one with its error) and make the process exit
    non-zero when a job failed.  With ``table``: collect that result table of every job."""

    def __init__(self, table: str | None = None, out: str | None = None):
        self.table, self.out = table, out
        self.progress = None

    def __getstate__(self):  # launchers pickle the callbacks into their workers; the watcher stays here
        return {**self.__dict__, "progress": None}

    def on_multirun_start(self, config, **kwargs) -> None:
        if self.table:  # the table collector of an experiment; the config's sweep_check validates
            return
        from hydra import compose  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
        from hydra._internal.core_plugins.basic_sweeper import (
            BasicSweeper,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
        )
        from hydra.core.override_parser.overrides_parser import (
            OverridesParser,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
        )

        parser = OverridesParser.create()
        task = [str(o) for o in config.hydra.overrides.task]
        # the sweep an experiment declares (hydra.sweeper.params) joins the command line's; a key given
        # on the command line replaces the experiment's, as Hydra's basic sweeper does
        given = {o.get_key_element() for o in parser.parse_overrides(task)}
        params = config.hydra.sweeper.get("params") or {}
        task += [f"{k}={v}" for k, v in params.items() if k not in given]
        jobs = [job for batch in BasicSweeper.split_arguments(parser.parse_overrides(task), None) for job in batch]

        if config.hydra.sweeper.get("_target_") != TARGET:  # the project's sweeper checks while composing
            for job in jobs:
                check_job(lambda: compose(config.hydra.job.config_name, overrides=list(job)), job)  # noqa: B023
        self.progress = SweepProgress(Path(config.hydra.sweep.dir), len(jobs))
        ACTIVE_SWEEP.update(dir=Path(config.hydra.sweep.dir), jobs=[list(j) for j in jobs], progress=self.progress)

    def on_multirun_end(self, config, **kwargs) -> None:
        global FAILED_JOBS
        if self.progress is not None:
            self.progress.stop()
        ACTIVE_SWEEP.clear()
        sweep = Path(config.hydra.sweep.dir)
        if not sweep.is_dir():
            return
        if self.table:
            print(f"summary: {aggregate(sweep, self.table, self.out)}")
            return
        frame = pd.read_csv(status(sweep))
        failed = int((frame.status == "failed").sum())
        print(f"sweep: {len(frame) - failed} of {len(frame)} jobs ok; {sweep / 'sweep_summary.csv'}")
        if failed:
            FAILED_JOBS += failed
            sys.stderr.write(f"error: {failed} of {len(frame)} sweep jobs failed (see {sweep / 'sweep_summary.csv'})\n")


def sweep_main(argv, module: str, doc: str, sweep_help: str, action, flags=(), **options) -> int:
    """The command line of a tool over a finished sweep: ``python -m MODULE SWEEP_DIR [--option ...]``;
    ``options`` are ``--name`` defaults, ``flags`` ``--name`` switches; ``action(sweep, args)`` returns
    the line to print."""
    ap = argparse.ArgumentParser(prog=f"python -m {module}", description=doc.split("\n\n")[0])
    ap.add_argument("sweep", help=sweep_help)
    for name, default in options.items():
        ap.add_argument(f"--{name}", default=default)
    for name in flags:
        ap.add_argument(f"--{name}", action="store_true")
    args = ap.parse_args(argv)
    if not Path(args.sweep).is_dir():
        sys.stderr.write(f"error: {args.sweep}: no such folder\n")
        return 2
    terminate_as_interrupt()
    try:
        print(action(Path(args.sweep), args))
    except SystemExit as exc:  # a refused input: its one line, status 2
        if not isinstance(exc.code, str):
            raise
        sys.stderr.write(exc.code.rstrip() + "\n")
        return 2
    except KeyboardInterrupt as exc:  # the tables are written atomically: none is half-written
        name, code = signal_of(exc)
        sys.stderr.write(f"error: interrupted ({name}); the tables written so far are whole, the rest not written\n")
        return code
    return 0


def main(argv=None) -> int:
    return sweep_main(
        argv,
        "pipeline.aggregate",
        __doc__,
        "a Hydra multirun dir",
        lambda sweep, a: f"summary: {aggregate(sweep, a.table)}",
        table="results/ship_encounter_metrics.csv",
    )


if __name__ == "__main__":
    sys.exit(main())
