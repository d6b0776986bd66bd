"""The configuration a replay reads: the project's composed ``detector``, ``bands`` and ``tcas``
groups (built in a forked process while the replay loads numba and its input, :func:`start_building`),
a detector group option by name (``do365a_sum``), or a user's YAML file of the same keys -- each
schema- and range-checked, a bad one a one-line error."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import yaml
from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException

from config.air import checks as air_checks
from config.air import schema as air
from config.checks import finite_everywhere
from config.errors import ConfigError, UserError, one_line
from config.resolvers import checks as resolver_checks
from config.resolvers import schema as resolvers
from models.fork_pool import in_background
from pipeline.compose import CONF_DIR, compose_raw

DEFAULT = "project"  # the project's composed group (conf/), as a run gets it


_GROUPS = ("detector", "bands")  # the project groups a daa replay reads
_BUILDING = None  # those groups being composed and built in a forked process (start_building)


def _build_groups():
    """Each group of :data:`_GROUPS` composed and built, or None where that raised (the group is then
    built again in process, where its error is reported)."""

    from config import experiment  # start-up: 0.2 s of imports (the ground schemas too), here in the fork

    cfg = compose_raw()
    out = {}
    for group in _GROUPS:
        try:
            out[group] = experiment.build_group(cfg, group)
        except Exception:  # noqa: BLE001 - reported by the in-process build (_project)
            out[group] = None
    return out


def start_building():
    """Compose the project config and build the replay's groups in a forked process
    (models.fork_pool.in_background) while this one loads numba and the input; :func:`_project`
    then takes the results (this process needs neither Hydra nor the config schemas)."""
    global _BUILDING
    if _BUILDING is None and _project.cache_info().currsize == 0:
        _BUILDING = in_background(_build_groups)


@lru_cache(maxsize=None)
def _built_in_background():
    global _BUILDING
    wait, _BUILDING = _BUILDING, None
    return wait() if wait is not None else {}


@lru_cache(maxsize=None)
def _project(group: str):
    """The project's composed ``group`` (conf/config.yaml's defaults), schema- and range-checked."""

    if _built_in_background().get(group) is not None:
        return _built_in_background()[group]
    from config import experiment  # start-up: only when the forked build failed (its error is reported here)

    try:
        return experiment.build_group(_composed_here(), group)
    except OmegaConfBaseException as exc:
        raise UserError(f"{group}: {one_line(getattr(exc, 'msg', str(exc)))}") from None


@lru_cache(maxsize=None)
def _composed_here():

    return compose_raw()


def load_detector(path=DEFAULT) -> air.DetectorConf:
    """The detector: the composed group, a group option by name (``do365a_sum``) or a YAML file."""
    if str(path) == DEFAULT:
        return _project("detector")
    path = Path(path)
    if not path.is_file() and _named_detector(str(path)):
        return _detector_option(str(path))
    if not path.is_file():
        options = ", ".join(
            sorted(p.stem for p in (CONF_DIR / "detector").glob("*.yaml") if not p.stem.startswith("pdaf"))
        )
        raise UserError(f"--detector: no such file {path}; expected a detector YAML file or one of {options}, tcas2")
    try:
        data = OmegaConf.load(path)
        if not OmegaConf.is_dict(data):
            raise ConfigError(f"--detector: {path} is not a YAML mapping of detector values")
        data.pop("defaults", None)  # the Hydra schema reference of group files
        merged = OmegaConf.merge(OmegaConf.structured(air.DetectorConf), data)
        det = OmegaConf.to_object(merged)
    except OmegaConfBaseException as exc:
        raise ConfigError(
            f"{path}: {getattr(exc, 'full_key', '')}: {one_line(getattr(exc, 'msg', str(exc)))}"
        ) from None
    except (UnicodeDecodeError, ValueError, yaml.YAMLError) as exc:
        raise ConfigError(f"--detector: {path} is not a detector YAML file ({type(exc).__name__})") from None
    finite_everywhere(det, path.name)
    air_checks.validate_detector(det, prefix=f"{path.name}")
    if det.kind != air.DetectorKind.dwc:
        raise ConfigError(f"{path.name}: kind: got {det.kind.value!r}; expected 'dwc' for the daa replay")
    return det


def _named_detector(name: str) -> bool:
    return "/" not in name and (CONF_DIR / "detector" / f"{name}.yaml").is_file() and not name.startswith("pdaf")


@lru_cache(maxsize=None)
def _detector_option(name: str) -> air.DetectorConf:
    """The project's ``detector=NAME`` group option, composed and checked."""

    try:
        from config import experiment  # start-up: a named detector option only

        det = experiment.build_group(compose_raw([f"detector={name}"]), "detector")
    except OmegaConfBaseException as exc:
        raise UserError(f"detector={name}: {one_line(getattr(exc, 'msg', str(exc)))}") from None
    if det.kind != air.DetectorKind.dwc:
        raise ConfigError(f"--detector {name}: kind: got {det.kind.value!r}; expected 'dwc' for the daa replay")
    return det


def load_bands(path=DEFAULT):
    """Band parameters: the composed ``bands`` group, or a user's file of the same keys."""

    if str(path) == DEFAULT:
        return _project("bands")
    return resolver_checks.load(path, resolvers.BandsParamsConf, resolver_checks.validate_bands, prefix="--solver")


def load_tcas(path=DEFAULT):
    """TCAS II table: the composed ``tcas`` group, or a user's file of the same keys."""

    if str(path) in (DEFAULT, "tcas2"):
        return _project("tcas")
    return resolver_checks.load(path, resolvers.TCASTableConf, resolver_checks.validate_tcas, prefix="--detector")
