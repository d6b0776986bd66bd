"""The project's Hydra sweeper (``hydra/sweeper: validating``, conf/config.yaml): the basic sweeper
whose one composition of every job also validates it against the project's schema.

Hydra's basic sweeper composes every job before launching it (``validate_batch_is_legal``) and
throws the result away; checking the schema as well meant composing every job a second time
(3-4 s of a warm ten-job ``experiment=paper``).  Here each job is composed once, by the same
``config_loader.load_sweep_config`` the basic sweeper uses, and checked on the spot; every job of
the sweep is checked before the sweep folder is created or the first job runs (a bad value stops
the sweep with one line naming the job).  With the joblib launcher its workers are started, and
import the project, while the jobs are checked (another 2-3 s of a warm ``experiment=paper``)."""

import os
import shutil
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional

from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
from hydra.core.config_store import ConfigStore
from hydra.core.override_parser.overrides_parser import OverridesParser
from omegaconf import open_dict

from pipeline.sweeper_name import TARGET


@dataclass
class ValidatingSweeperConf:
    _target_: str = TARGET
    max_batch_size: Optional[int] = None
    params: Optional[Dict[str, str]] = None


ConfigStore.instance().store(
    group="hydra/sweeper", name="validating", node=ValidatingSweeperConf, provider="daa_workbench"
)


def _subdir_of(cfg, num: int, job) -> str:
    """The job's ``hydra.sweep.subdir`` as the launcher will resolve it (job number ``num``)."""
    from omegaconf import OmegaConf  # lazy: Hydra imports the plug-in at every start

    with open_dict(cfg):
        cfg.hydra.job.num = num
        if cfg.hydra.job.get("override_dirname") in (None, "", "???"):
            cfg.hydra.job.override_dirname = ",".join(sorted(str(o) for o in job))
    try:
        return str(OmegaConf.select(cfg, "hydra.sweep.subdir", throw_on_resolution_failure=True))
    except Exception:  # noqa: BLE001 - what Hydra itself will report when the job starts
        return f"<job {num}>"


def _refuse(line: str) -> None:
    """Stop the sweep before any job runs: one line, status 2."""
    from config.errors import UserError  # lazy: Hydra imports the plug-in at every start
    from pipeline.describe import fail  # lazy: Hydra imports the plug-in at every start

    fail(UserError(line))


def _job_part(cfg):
    """The job's config without its ``hydra`` node (as ``hydra.compose`` returns it; the launcher
    fills ``hydra.job.num`` and friends later)."""
    with open_dict(cfg):
        del cfg["hydra"]
    return cfg


class ValidatingSweeper(BasicSweeper):
    def sweep(self, arguments: List[str]) -> Any:
        from pipeline.describe import check_job  # lazy: Hydra imports the plug-in at every start

        self._check_launcher()
        warm = self._start_workers()
        loader = self.hydra_context.config_loader
        parser = OverridesParser.create(config_loader=loader)
        overrides = parser.parse_overrides(self._parse_config() + list(arguments))  # as BasicSweeper.sweep
        subdirs: Dict[str, List[str]] = {}
        seen: Dict[tuple, int] = {}
        try:
            for batch in self.split_arguments(overrides, None):
                for job in batch:
                    same = tuple(sorted(str(o) for o in job))
                    if same in seen:
                        _refuse(
                            f"{' '.join(job) or 'the sweep'}: jobs {seen[same]} and {len(subdirs)} are the same job "
                            "(a value given twice); expected each job once"
                        )
                    seen[same] = len(subdirs)
                    composed = {}

                    def compose(job=job, composed=composed):
                        composed["cfg"] = loader.load_sweep_config(master_config=self.config, sweep_overrides=list(job))
                        return _job_part(composed["cfg"].copy())

                    check_job(compose, job)
                    subdir = _subdir_of(composed["cfg"], len(subdirs), job)
                    if not subdir.startswith("<job") and (
                        os.path.isabs(subdir) or os.path.normpath(subdir).split(os.sep)[0] in ("..", ".")
                    ):
                        _refuse(
                            f"hydra.sweep.subdir: job {' '.join(job)} would write into {subdir!r}, outside the sweep "
                            "folder; expected a relative folder inside it (the default ${hydra.job.num}_${scenario.name})"
                        )
                    if subdir in subdirs:
                        _refuse(
                            f"hydra.sweep.subdir: jobs {' '.join(subdirs[subdir])} and {' '.join(job)} both write "
                            f"into {subdir!r}; expected one folder per job (the default ${{hydra.job.num}})"
                        )
                    subdirs[subdir] = list(job)
        except SystemExit:  # a bad job: stop the workers at once rather than wait for their imports
            if warm is not None:
                from joblib.externals.loky import reusable_executor  # lazy: Hydra imports the plug-in at every start

                if reusable_executor._executor is not None:  # the one the thread's Parallel started
                    reusable_executor._executor.shutdown(wait=False, kill_workers=True)
            raise
        if warm is not None:
            warm.join()
        with self._sweep_lock():
            try:
                return super().sweep(arguments)
            except Exception as exc:  # noqa: BLE001 - the scheduler refusing the jobs is the user's to fix
                if type(exc).__name__ != "FailedJobError":
                    raise
                from config.errors import UserError, one_line  # lazy: Hydra imports the plug-in at every start
                from pipeline.describe import fail  # lazy: Hydra imports the plug-in at every start

                fail(
                    UserError(
                        f"hydra/launcher: the scheduler refused the jobs ({one_line(str(exc))[:200]}); "
                        "expected a reachable SLURM controller"
                    )
                )

    def _sweep_lock(self):
        """``SWEEP_DIR/.sweep.lock`` (the launching process's pid), taken before any job writes there:
        a second sweep into a live sweep dir stops with one line and touches none of its jobs."""

        from config.errors import UserError  # lazy: Hydra imports the plug-in at every start
        from pipeline.describe import fail  # lazy: Hydra imports the plug-in at every start
        from pipeline.run_dirs import RunDirLock  # lazy: Hydra imports the plug-in at every start

        lock = RunDirLock(Path(os.path.abspath(str(self.config.hydra.sweep.dir))), ".sweep.lock", "hydra.sweep.dir")
        try:
            lock.__enter__()
        except UserError as exc:
            fail(exc)
        except OSError as exc:
            fail(
                UserError(
                    f"hydra.sweep.dir: cannot create it ({exc.strerror or type(exc).__name__}); expected a writable folder"
                )
            )
        return lock

    def _check_launcher(self):
        """The launcher's own settings, before anything starts: joblib's ``n_jobs`` within what this
        machine can run, and a SLURM launcher only where SLURM is installed."""

        from config.errors import UserError  # lazy: Hydra imports the plug-in at every start
        from pipeline.describe import fail  # lazy: Hydra imports the plug-in at every start

        name = type(self.launcher).__name__
        if name == "JoblibLauncher":
            n = self.launcher.joblib.get("n_jobs")
            cpus = os.cpu_count() or 1
            if not (isinstance(n, int) and (n == -1 or 1 <= n <= 4 * cpus)):
                fail(
                    UserError(
                        f"hydra.launcher.n_jobs: got {n}; expected 1..{4 * cpus} workers (at most 4 per CPU) or -1 (one per CPU)"
                    )
                )
        elif "Slurm" in name and shutil.which("sbatch") is None:
            fail(
                UserError(
                    "hydra/launcher: got submitit_slurm; expected a machine with SLURM (no sbatch on PATH): "
                    "use hydra/launcher=joblib or basic here"
                )
            )

    def _start_workers(self):
        """With the joblib launcher: start its worker processes, each importing the project
        (:func:`pipeline.run.preload`), in a thread while the jobs are checked here; the launcher's
        ``Parallel`` with the same settings then reuses those workers (loky's reusable executor)."""
        launcher = self.launcher
        if type(launcher).__name__ != "JoblibLauncher":
            return None

        from hydra_plugins.hydra_joblib_launcher._core import (
            process_joblib_cfg,  # lazy: Hydra imports the plug-in at every start
        )
        from joblib import Parallel, delayed, effective_n_jobs  # lazy: Hydra imports the plug-in at every start

        from pipeline.run import preload  # lazy: Hydra imports the plug-in at every start

        params = dict(launcher.joblib)
        params["backend"] = "loky"  # as the launcher does
        process_joblib_cfg(params)
        n = effective_n_jobs(params.get("n_jobs"))

        driver = os.getpid()  # the workers end with it, even before their first job

        def warm():
            try:
                Parallel(**params)(delayed(preload)(driver) for _ in range(n))
            except Exception:  # a head start only: the launcher's own Parallel reports what is wrong
                pass

        thread = threading.Thread(target=warm, daemon=True)
        thread.start()
        return thread

    def validate_batch_is_legal(self, batch) -> None:
        """Every job was composed and checked by :meth:`sweep` before the first batch."""
