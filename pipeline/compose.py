"""The project's configuration as Hydra composes it, for tools that are not Hydra apps
(``pipeline.replay.cli``, the benchmarks, the tests): no project YAML is read any other way."""

from __future__ import annotations

from pathlib import Path

from config import experiment
from config.errors import UserError
from pipeline.describe import describe, null_parent, to_schema

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"


def compose_raw(overrides=()):
    """The composed DictConfig of ``conf/config.yaml`` with ``overrides``."""
    from hydra import (  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
        compose,
        initialize_config_dir,
    )
    from hydra.core.global_hydra import (
        GlobalHydra,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
    )

    experiment.register()
    if GlobalHydra.instance().is_initialized():
        GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        try:
            return compose("config", overrides=list(overrides))
        except AssertionError as exc:
            err = null_parent(exc, overrides)
            if err is None:
                raise
            raise err from None


def project_config(overrides=()):
    """The composed and validated config (``experiment.Config``) a run with ``overrides`` would get;
    a bad override raises a UserError naming the field."""
    from omegaconf.errors import (
        OmegaConfBaseException,  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it
    )

    try:
        raw = compose_raw(overrides)
    except (OmegaConfBaseException, Exception) as exc:  # Hydra's composition errors
        if isinstance(exc, UserError):
            raise
        from hydra.errors import HydraException  # lazy: start-up (hydra about 0.3 s to import), only this path needs it

        if isinstance(exc, (HydraException, OmegaConfBaseException)):
            raise UserError(describe(exc)) from None
        raise
    return to_schema(raw)
