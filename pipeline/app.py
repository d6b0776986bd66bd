"""Command-line front end: Hydra config in, one pipeline run out.

User errors (a bad config value, a missing file) print one line naming the
field and what was expected, exit with status 2 and leave no run dir that
looks complete.  Bugs keep their traceback.
"""
from __future__ import annotations

import logging
import os
import re
import shutil
import sys
from pathlib import Path

from omegaconf import DictConfig
from omegaconf.errors import OmegaConfBaseException

from pipeline import run as pipeline_run
from config import experiment
from config.errors import UserError, one_line

log = logging.getLogger("pipeline")


def to_schema(cfg: DictConfig) -> experiment.Config:
    """DictConfig -> validated plain dataclasses (the stages never see DictConfig)."""
    try:
        return experiment.build(cfg)
    except OmegaConfBaseException as exc:
        raise UserError(describe(exc)) from None


def _run_dir() -> Path:
    from hydra.core.hydra_config import HydraConfig

    return Path(HydraConfig.get().runtime.output_dir)


def _multirun() -> bool:
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    return HydraConfig.get().mode == RunMode.MULTIRUN


def execute(cfg: DictConfig) -> str:
    run_dir = _run_dir()
    try:
        obj = to_schema(cfg)
        manifest = pipeline_run.run(obj, run_dir)
    except UserError as exc:
        if _multirun():  # one failed job of a sweep: a row with its error, the sweep goes on
            sys.stderr.write(f"error: {one_line(str(exc))}\n")
            run_dir.mkdir(parents=True, exist_ok=True)
            (run_dir / "error.txt").write_text(one_line(str(exc)) + "\n")
            return str(run_dir)
        _discard(run_dir)
        fail(exc)
    print(f"results: {run_dir / 'results'}")
    print(f"tables:  {run_dir / 'tables'}")
    print(f"figures: {run_dir / 'figures'}")
    print(f"manifest: {manifest}")
    return str(run_dir)


def _discard(run_dir: Path):
    """Remove a run dir that holds no result yet (only Hydra's bookkeeping and
    the config snapshot); anything else stays, without a manifest."""
    keep = (".hydra", "config_resolved.yaml")
    if run_dir.is_dir() and all(p.name in keep or p.suffix == ".log" or (p.is_dir() and not any(p.iterdir()))
                                for p in run_dir.iterdir()):
        shutil.rmtree(run_dir, ignore_errors=True)


def fail(exc: BaseException, code: int = 2):
    sys.stderr.write(f"error: {one_line(str(exc))}\n")
    sys.exit(code)


def _allowed_keys(object_type) -> str:
    keys = experiment.allowed_keys(object_type) if isinstance(object_type, type) else []
    return f"; allowed keys: {', '.join(keys)}" if keys else ""


def _of_kind(object_type) -> str:
    """" of the 'sea' scenario kind's USVConf" for a group schema, else ""."""
    if not isinstance(object_type, type):
        return ""
    for kind, groups in experiment.kinds().items():
        for cls in groups.values():
            if cls is object_type:
                return f" of the '{kind}' scenario kind's {object_type.__name__}"
    return ""


def describe(exc: BaseException) -> str:
    """One line naming the field and what was expected, from Hydra/OmegaConf errors."""
    chain = []
    e = exc
    while e is not None and e not in chain:
        chain.append(e)
        e = e.__cause__ or e.__context__
    for e in chain:
        if isinstance(e, OmegaConfBaseException) and getattr(e, "full_key", None):
            msg = getattr(e, "msg", None) or str(e).splitlines()[0]
            msg = msg.splitlines()[0]
            if "not in" in msg:  # "Key 'x' not in 'ScenarioConf'" / "... is not in struct"
                obj = getattr(e, "object_type", None)
                return f"{e.full_key}: unknown key{_of_kind(obj)}{_allowed_keys(obj)}"
            return f"{e.full_key}: {msg}"
    text = str(exc)
    m = re.search(r"Could not find '([^']+)'", text)
    if m:
        group, _, option = m.group(1).rpartition("/")
        opts = re.findall(r"^\s+(\S+)\s*$", text.split("Available options", 1)[-1], flags=re.M)
        allowed = f"; available: {', '.join(opts)}" if opts else ""
        return f"{group or 'config'}={option}: no such config option{allowed}"
    return one_line(text)


def main(hydra_main) -> None:
    """Run the Hydra entry point, turning config/composition errors into one line."""
    os.environ.setdefault("HYDRA_FULL_ERROR", "1")
    from hydra.errors import HydraException

    try:
        hydra_main()
    except UserError as exc:
        fail(exc)
    except (HydraException, OmegaConfBaseException) as exc:
        fail(UserError(describe(exc)))
