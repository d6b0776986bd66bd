"""The one line a user error becomes: a Hydra / OmegaConf composition error named by its field
(:func:`describe`), a composed config turned into the validated objects (:func:`to_schema`), and the
exit with that line (:func:`fail`).  Used by the driver (``pipeline.app``), the sweep tools
(``pipeline.aggregate``), the project's sweeper and ``pipeline.compose``; it imports none of them."""

from __future__ import annotations

import re
import sys

from omegaconf import DictConfig
from omegaconf.errors import OmegaConfBaseException

from config import checks, experiment
from config.errors import UserError, one_line


def to_schema(cfg: DictConfig) -> experiment.Config:
    """DictConfig -> validated plain dataclasses (the stages never see DictConfig)."""
    try:
        return experiment.build(cfg)
    except OmegaConfBaseException as exc:
        raise UserError(describe(exc)) from None


def null_parent(exc: BaseException, overrides) -> UserError | None:
    """The one line for OmegaConf's assertion when an override sets a key below a null node (``+a.b=1``
    with ``a`` null); None for any other assertion."""
    if not isinstance(exc, AssertionError) or "Unexpected type for root: NoneType" not in str(exc):
        return None
    keys = [o.partition("=")[0] for o in overrides if "=" in o and "." in o.partition("=")[0]]
    keys = [k for k in keys if k.startswith("+")] or keys
    key = keys[0].lstrip("+~") if keys else "KEY"
    return UserError(
        f"{key}: its parent is null here, so it has no field to set; choose the option first "
        "(python run.py --info defaults lists the groups, e.g. scenario/own_profile=uas_small)"
    )


def fail(exc: BaseException, code: int = 2):
    sys.stderr.write(f"error: {one_line(str(exc))}\n")
    sys.exit(code)


def _allowed_keys(object_type) -> str:
    keys = checks.allowed_keys(object_type) if isinstance(object_type, type) else []
    return f"; allowed keys: {', '.join(keys)}" if keys else ""


def _of_kind(object_type) -> str:
    """ " of the 'sea' scenario kind's USVConf" for a group schema, else ""."""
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


def check_job(composed, job) -> None:
    """Validate one sweep job's config, ``composed()``, against the schema; a bad one stops the
    process with one line naming the job."""
    from hydra.errors import HydraException  # lazy: start-up (hydra about 0.3 s to import), only this path needs it

    try:
        to_schema(composed())
    except UserError as exc:
        fail(UserError(f"{exc} (sweep job {' '.join(job)})"))
    except (HydraException, OmegaConfBaseException) as exc:
        fail(UserError(f"{describe(exc)} (sweep job {' '.join(job)})"))
