"""``.hydra/config.pickle`` and ``job_return.pickle`` of every job, whole or not at all.

Hydra's ``PickleJobInfoCallback`` opens the file, then pickles into it: when
pickling fails the job keeps an empty file.  It does fail in joblib (loky)
workers: Hydra's plugin scanner re-executes already imported plugin modules,
so the launcher's config class (``JobLibLauncherConf``) held by the job's
config is no longer the class its module names, and pickle refuses it.  This
callback pickles to memory first, falls back to a plain copy of the config
(the same keys and values, no structured-config classes) when the structured
one cannot be pickled, and writes the file atomically.  ``python run.py
--experimental-rerun RUN_DIR/.hydra/config.pickle`` reads either.
"""

from __future__ import annotations

import copy
import os
import pickle
from pathlib import Path
from typing import Any

from hydra.experimental.callbacks import PickleJobInfoCallback
from omegaconf import DictConfig, OmegaConf, open_dict


def _plain(cfg):
    """A copy without structured-config classes, except the ``hydra`` node: a HydraConf again
    (what ``--experimental-rerun`` asserts), its launcher and sweeper as plain mappings."""
    if not isinstance(cfg, DictConfig):
        return cfg
    from hydra.conf import HydraConf  # lazy: start-up (hydra about 0.3 s to import), only this path needs it

    data = OmegaConf.to_container(cfg, resolve=False)
    hydra = data.pop("hydra", None)
    out = OmegaConf.create(data)
    if hydra is not None:
        base = OmegaConf.structured(HydraConf)
        OmegaConf.set_struct(base, False)  # the composed node has keys HydraConf does not declare
        with open_dict(out):
            out.hydra = OmegaConf.merge(base, hydra)
    OmegaConf.set_struct(out, OmegaConf.is_struct(cfg))
    return out


def _plain_copy(obj: Any) -> Any:
    """The object with every DictConfig in it (a config, or a JobReturn's two) as a plain DictConfig."""
    if isinstance(obj, DictConfig):
        return _plain(obj)
    out = copy.copy(obj)
    for name in ("cfg", "hydra_cfg"):
        if isinstance(getattr(out, name, None), DictConfig):
            setattr(out, name, _plain(getattr(out, name)))
    return out


class JobInfoPickle(PickleJobInfoCallback):
    """Hydra's job-info pickles, never empty (module docstring)."""

    def _save_pickle(self, obj: Any, filename: str, output_dir: Path) -> None:
        output_dir = Path(output_dir)
        output_dir.mkdir(parents=True, exist_ok=True)
        try:
            data = pickle.dumps(obj, protocol=4)
        except (pickle.PicklingError, TypeError, AttributeError):
            data = pickle.dumps(_plain_copy(obj), protocol=4)
        tmp = output_dir / f".{filename}.tmp"
        tmp.write_bytes(data)
        os.replace(tmp, output_dir / filename)
