"""Command-line front end: Hydra config in, one pipeline run out.

User errors (a bad config value, a missing file) print one line naming the
field and what was expected, exit with status 2 and leave no run dir that
looks complete.  Bugs keep their traceback.
"""

from __future__ import annotations

import errno
import logging
import os
import shutil
import signal
import sys
import traceback
from pathlib import Path

from hydra.experimental.callback import Callback
from omegaconf import DictConfig
from omegaconf.errors import OmegaConfBaseException

from config.errors import UserError, one_line, signal_of, terminate_as_interrupt
from pipeline import aggregate
from pipeline import run as pipeline_run
from pipeline.cache import store as cache
from pipeline.describe import describe, fail, null_parent, to_schema  # noqa: F401 - the driver's names of old
from pipeline.parent_watch import exit_with_parent
from pipeline.run_dirs import (  # noqa: F401 - the driver's names of old
    INTERRUPTED,
    RunDirLock,
    interrupted_text,
    is_interrupted_text,
    mark_interrupted,
)

log = logging.getLogger("pipeline")
_IN_FLIGHT: list = []  # run dirs a Ctrl-C stopped, for the one line main prints
_DISK_ERRORS = {errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EPERM}


def _run_dir() -> Path:
    from hydra.core.hydra_config import (
        HydraConfig,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
    )

    return Path(HydraConfig.get().runtime.output_dir)


def _multirun() -> bool:
    from hydra.core.hydra_config import (
        HydraConfig,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
    )
    from hydra.types import RunMode  # lazy: start-up (hydra about 0.3 s to import), only this path needs it

    return HydraConfig.get().mode == RunMode.MULTIRUN


class RunDirGuard(Callback):
    """Hydra callback (``hydra.callbacks.run_dir_lock``): a single run takes its run dir's
    :class:`RunDirLock` in ``on_run_start``, before Hydra writes ``.hydra/`` there, so a run
    refused because a live process holds the dir changes none of that process's files."""

    def on_run_start(self, config: DictConfig, **kwargs) -> None:
        run_dir = Path(os.path.abspath(str(config.hydra.run.dir)))  # as Hydra's run_job makes it
        try:
            RunDirLock(run_dir).__enter__()
        except UserError as exc:
            fail(exc)  # SystemExit: Hydra turns a callback's Exception into a warning and goes on
        except OSError as exc:
            fail(
                UserError(
                    f"hydra.run.dir: cannot create {run_dir} ({exc.strerror or type(exc).__name__}); "
                    "expected a writable folder"
                )
            )

    def on_run_end(self, config: DictConfig, **kwargs) -> None:
        lock = Path(os.path.abspath(str(config.hydra.run.dir))) / ".run.lock"
        try:
            if lock.read_text().strip() == str(os.getpid()):
                lock.unlink()
        except OSError:
            pass


def _watch_parent() -> None:
    """In a worker of a parallel sweep (joblib/loky launcher): exit as soon as the process that
    started the sweep is gone, instead of idling for minutes after a killed sweep."""
    from hydra.core.hydra_config import (
        HydraConfig,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
    )

    launcher = str(HydraConfig.get().launcher.get("_target_", ""))
    if "joblib" not in launcher or getattr(_watch_parent, "started", False):
        return

    # Ctrl-C reaches every process of the terminal's group: the launching process handles it (stops
    # the workers, marks their run dirs, writes the summary); a worker's own traceback would only add noise
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    exit_with_parent(os.getppid())
    _watch_parent.started = True


def _interrupt_behind(exc: BaseException):
    """The Ctrl-C / SIGTERM that surfaced inside a compiled (numba) function as a SystemError."""
    cause = exc.__cause__ or exc.__context__
    return cause if isinstance(exc, SystemError) and isinstance(cause, KeyboardInterrupt) else None


def execute(cfg: DictConfig) -> str:
    run_dir = _run_dir()
    if _multirun():
        _watch_parent()
    try:
        with RunDirLock(run_dir):
            return _execute(cfg, run_dir)
    except KeyboardInterrupt as exc:
        mark_interrupted(run_dir, signal_of(exc)[0])
        _IN_FLIGHT.append(run_dir)
        raise
    except OSError as exc:  # a full disk or an unwritable run dir: the user's to fix, one line
        if exc.errno not in _DISK_ERRORS:
            raise
        err = UserError(
            f"hydra.run.dir: cannot write into {run_dir} ({exc.strerror or type(exc).__name__}); "
            "expected a writable folder with free space"
        )
        if _multirun():
            return _failed_job(run_dir, err)
        _discard(run_dir)
        fail(err)
    except UserError as exc:
        if _multirun():
            return _failed_job(run_dir, exc)
        _discard(run_dir)
        fail(exc)
    except Exception as exc:  # a bug: in a sweep a row with its error, else the traceback
        stop = _interrupt_behind(exc)
        if stop is not None:  # Ctrl-C inside a compiled loop: an interruption, not a failed job
            mark_interrupted(run_dir, signal_of(stop)[0])
            _IN_FLIGHT.append(run_dir)
            raise stop from None
        if _multirun():
            (run_dir / "traceback.txt").write_text(traceback.format_exc())
            return _failed_job(run_dir, exc)
        raise


def _failed_job(run_dir: Path, exc: BaseException) -> str:
    """One failed job of a sweep: ``error.txt`` for the summary, the sweep goes on."""
    text = one_line(str(exc)) if isinstance(exc, UserError) else f"{type(exc).__name__}: {one_line(str(exc))}"
    sys.stderr.write(f"error: {text}\n")
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "error.txt").write_text(text + "\n")
    except OSError as exc:  # the full disk that failed the job refuses its note too: the summary says "no manifest"
        if exc.errno not in _DISK_ERRORS:
            raise
    return str(run_dir)


def _execute(cfg: DictConfig, run_dir: Path) -> str:
    obj = to_schema(cfg)
    if obj.cache.enabled:
        cache.usable_dir(obj.cache.dir)
    manifest = pipeline_run.run(obj, run_dir, compile_ahead=not _multirun())
    print(f"results: {run_dir / 'results'}")
    print(f"tables:  {run_dir / 'tables'}")
    print(f"figures: {run_dir / 'figures'}")
    print(f"manifest: {manifest}")
    return str(run_dir)


def _discard(run_dir: Path):
    """Remove a run dir that holds no result yet (only Hydra's bookkeeping and
    the config snapshot); anything else stays, without a manifest."""
    keep = (".hydra", "config_resolved.yaml")
    if run_dir.is_dir() and all(
        p.name in keep or p.suffix == ".log" or (p.is_dir() and not any(p.iterdir())) for p in run_dir.iterdir()
    ):
        shutil.rmtree(run_dir, ignore_errors=True)


def main(hydra_main) -> None:
    """Run the Hydra entry point, turning config/composition errors into one line."""
    os.environ.setdefault("HYDRA_FULL_ERROR", "1")
    from hydra.errors import HydraException  # lazy: start-up (hydra about 0.3 s to import), only this path needs it

    terminate_as_interrupt()
    try:
        check_logging_overrides(sys.argv[1:])
        check_user_config_dirs(sys.argv[1:])
        hydra_main()

        if aggregate.FAILED_JOBS or aggregate.FAILED_STUDIES:
            sys.exit(1)
    except KeyboardInterrupt as exc:
        interrupted(exc)
    except UserError as exc:
        fail(exc)
    except (HydraException, OmegaConfBaseException) as exc:
        fail(UserError(describe(exc)))
    except AssertionError as exc:  # OmegaConf.update under a node that is null (a +key below an unset group)
        err = null_parent(exc, sys.argv[1:])
        if err is None:
            raise
        fail(err)
    except ValueError as exc:  # Hydra's composition: a group given null on the command line
        if "Config group override must be" not in str(exc):
            raise
        groups = [a.partition("=")[0] for a in sys.argv[1:] if a.partition("=")[2].lower() in ("null", "none", "~")]
        name = groups[0] if groups else "GROUP"
        fail(
            UserError(
                f"{name}=null: a config group takes the name of one of its options (python run.py --info defaults "
                f"lists them); to leave a group out use ~{name}, where the scenario kind has no use for it"
            )
        )


MAX_YAML_NODES = 1_000_000  # a config that expands beyond this many nodes is no config (a YAML alias bomb)


def check_user_config_dirs(argv) -> None:
    """The YAML files of a user's ``--config-dir`` (``-cd``) are read as node graphs before Hydra
    composes them: one whose aliases expand past :data:`MAX_YAML_NODES` nodes (a "billion laughs")
    is refused with one line, instead of minutes of CPU that ignore Ctrl-C."""
    import yaml  # lazy: start-up, only a user config dir needs it

    dirs = [argv[k + 1] for k, a in enumerate(argv[:-1]) if a in ("--config-dir", "-cd")]
    dirs += [a.split("=", 1)[1] for a in argv if a.startswith("--config-dir=")]
    for d in dirs:
        for f in sorted(Path(d).rglob("*.yaml")) if Path(d).is_dir() else []:
            try:
                root = yaml.compose(f.read_text(), Loader=yaml.SafeLoader)
            except (OSError, UnicodeDecodeError, yaml.YAMLError):
                continue  # Hydra's own error names the file
            if root is not None and _expanded_size(root, {}) > MAX_YAML_NODES:
                raise UserError(
                    f"--config-dir: {f} expands to more than {MAX_YAML_NODES} YAML nodes through its aliases; "
                    "expected a config (a YAML alias bomb is refused)"
                )


def _expanded_size(node, memo: dict) -> int:
    """How many nodes ``node`` becomes once every alias is copied out (each shared node counted once
    per reference, computed once)."""
    import yaml  # lazy: start-up, only a user config dir needs it

    key = id(node)
    if key in memo:
        return memo[key]
    memo[key] = 1  # a cycle counts once
    if isinstance(node, yaml.SequenceNode):
        size = 1 + sum(_expanded_size(c, memo) for c in node.value)
    elif isinstance(node, yaml.MappingNode):
        size = 1 + sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
    else:
        size = 1
    memo[key] = min(size, MAX_YAML_NODES + 1)
    return memo[key]


def check_logging_overrides(argv) -> None:
    """A logging level given on the command line (``hydra.job_logging.root.level=X``, any handler or
    logger below ``hydra.job_logging`` / ``hydra.hydra_logging``) must be one logging knows: Hydra
    configures logging after making the run dir, so a bad one used to leave a traceback and a dir."""
    for arg in argv:
        key, eq, value = arg.lstrip("+~").partition("=")
        if not eq or not key.endswith(".level") or not key.startswith(("hydra.job_logging.", "hydra.hydra_logging.")):
            continue
        name = value.strip().strip("'\"")
        known = [lv for lv in ("CRITICAL", "ERROR", "WARNING", "INFO", "DEBUG", "NOTSET")]
        if name not in known and not name.isdigit():
            raise UserError(f"{key}: got {name!r}; expected a logging level, one of {', '.join(known)}")


def interrupted(exc: BaseException | None = None) -> None:
    """Ctrl-C (exit status 130) or SIGTERM (143): one line.  Finished runs stay as they are; the run
    dirs in flight get ``error.txt`` (no manifest: incomplete) and lose their lock; a sweep still
    writes ``sweep_summary.csv``, its stopped and never-started jobs as rows of their own."""

    name, code = signal_of(exc)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second signal must not cut the summary short
    signal.signal(signal.SIGTERM, signal.SIG_IGN)

    summary = aggregate.interrupted_sweep(name)
    if summary is not None:
        sys.stderr.write(f"error: interrupted ({name}): {summary}\n")
    else:
        where = f"; {_IN_FLIGHT[-1]} is incomplete (no manifest.json)" if _IN_FLIGHT else ""
        sys.stderr.write(f"error: interrupted ({name}){where}\n")
    sys.exit(code)
