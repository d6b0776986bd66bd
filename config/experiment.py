"""The composed experiment: root schema, ConfigStore registration, the groups each scenario
kind takes, and :func:`build` (composed DictConfig -> typed, range-checked config objects).

Hydra checks keys and types while composing; :func:`build` merges each group into its kind's
dataclass (unknown keys, types, missing values) and runs the kind's range checks, naming the
field's full path.  A group the kind does not take must be null.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, fields
from typing import Any, Optional

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING

from config import budget
from config.air.checks import validate_detector, validate_scenario, validate_vehicle
from config.air.models import validate_envelope
from config.air.schema import DetectorConf, DetectorKind, ScenarioConf, VehicleConf
from config.budget import LimitsConf
from config.checks import MAX_SEED, check_keys, finite_everywhere, seeds_non_negative, types_match
from config.checks import expect as _check
from config.errors import ConfigError
from config.ground import checks as ground_checks
from config.resolvers import checks as resolver_checks
from config.resolvers import models as resolver_models
from config.resolvers import schema as resolvers
from config.safety import checks as safety_checks
from config.safety import schema as safety
from config.sea import checks as sea_checks
from config.sea import schema as sea
from config.surveillance import checks as surveillance_checks
from config.surveillance import schema as sv
from config.traffic import checks as traffic_checks
from config.traffic import models as traffic_models
from config.traffic import schema as traffic


@dataclass
class CacheConf:
    enabled: bool = MISSING
    """reuse stage results whose key (code, input bytes, config) matches"""
    dir: Optional[str] = MISSING
    """absolute; None -> <project>/.cache/pipeline; env PIPELINE_CACHE_DIR wins"""


@dataclass
class PlotConf:
    enabled: bool = MISSING
    """draw the run's figures"""
    dpi: int = MISSING
    """resolution of the PNG figures"""
    bands_time_s: Optional[float] = MISSING
    """air runs: bands at this time (default: first corrective alert)"""


@dataclass
class Config:
    """Composed experiment.  The groups are typed by the scenario's kind (see
    :func:`kinds`) and checked in :func:`build`; Hydra composes them, each
    kind choosing its own options in ``conf/kind/<kind>.yaml``."""

    scenario: Any = MISSING
    """what is simulated: its kind (air, ground, sea, traffic, safety) picks every other group's schema"""
    vehicle: Any = None
    """the safety kind has none (the tracks carry their own dynamics)"""
    detector: Any = None
    """the alerting logic (air, traffic, safety: DWC or CA; sea: the radar and PDAF)"""
    bands: Any = None
    """air: guidance band parameters (resolvers.BandsParamsConf)"""
    tcas: Any = None
    """air: TCAS II table for Tables 2-3 (resolvers.TCASTableConf)"""
    solver: Any = None
    """what resolves a conflict (air: bands, TCAS II, a plug-in; sea: the NMPC; ground: the risk route; safety: the pilot)"""
    cost: Any = None
    """air resolution: resolvers.CostConf (group cost/)"""
    recover: Any = None
    """air resolution: resolvers.RecoverConf (group recover/)"""
    surveillance: Any = None
    """safety: the sensor and tracker the DAA sees the intruder with (surveillance/)"""
    seed: int = MISSING
    """the run's seed: every random draw that no group seeds itself"""
    cache: CacheConf = MISSING
    """the stage cache"""
    plot: PlotConf = MISSING
    """the figures"""
    limits: LimitsConf = MISSING
    """size budget (config.budget)"""


GROUPS = ("scenario", "vehicle", "detector", "bands", "tcas", "solver", "cost", "recover", "surveillance")


def register() -> None:
    """Root schema plus one schema per group option kind; every group YAML starts
    from its schema (``defaults: [<schema>, _self_]``) so Hydra type-checks
    keys and values while composing."""

    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it

    from config.ground import schema as g  # lazy: `g` is a loop variable elsewhere in this module

    if not OmegaConf.has_resolver("pid"):  # run dirs: ${now:...}_${pid:} is unique per process
        OmegaConf.register_new_resolver("pid", os.getpid)
    cs = ConfigStore.instance()
    cs.store(name="base_config", node=Config)
    for group, name, node in (
        ("scenario", "schema_air", ScenarioConf),
        ("scenario", "schema_ground", g.GroundScenarioConf),
        ("scenario", "schema_sea", sea.SeaScenarioConf),
        ("scenario", "schema_traffic", traffic.TrafficScenarioConf),
        ("scenario", "schema_safety", safety.SafetyScenarioConf),
        ("solver", "schema_pilot_bands", safety.PilotConf),
        ("solver", "schema_pilot_degas", safety.OperatorConf),
        ("vehicle", "schema_traffic_mix", traffic.TrafficMixConf),
        ("solver", "schema_traffic_bands", traffic.TrafficBandsConf),
        ("vehicle", "schema_aircraft", VehicleConf),
        ("vehicle", "schema_uav", g.UAVConf),
        ("vehicle", "schema_usv", sea.USVConf),
        ("detector", "schema_detector", DetectorConf),
        ("detector", "schema_radar", sea.RadarConf),
        ("solver", "schema_risk_route", g.RiskRouteConf),
        ("solver", "schema_nmpc", sea.NMPCConf),
        ("solver", "schema_bands", resolvers.BandsConf),
        ("solver", "schema_tcas", resolvers.TCASConf),
        ("solver", "schema_plugin", resolvers.PluginConf),
        ("cost", "schema_cost", resolvers.CostConf),
        ("recover", "schema_recover", resolvers.RecoverConf),
        ("surveillance", "schema_surveillance", sv.SurveillanceConf),
    ):
        cs.store(group=group, name=name, node=node)


def kinds() -> dict:
    """The groups each scenario kind takes, with their schema; a group absent here must be null."""
    from config.ground import schema as g  # lazy: `g` is a loop variable elsewhere in this module

    return {
        "air": {
            "scenario": ScenarioConf,
            "vehicle": VehicleConf,
            "detector": DetectorConf,
            "bands": resolvers.BandsParamsConf,
            "tcas": resolvers.TCASTableConf,
            "cost": resolvers.CostConf,
            "recover": resolvers.RecoverConf,
            "solver": AIR_SOLVERS,
            "surveillance": sv.SurveillanceConf,  # optional: null, the true states
        },
        "ground": {"scenario": g.GroundScenarioConf, "vehicle": g.UAVConf, "solver": g.RiskRouteConf},
        "sea": {
            "scenario": sea.SeaScenarioConf,
            "vehicle": sea.USVConf,
            "solver": sea.NMPCConf,
            "detector": sea.RadarConf,
        },
        "traffic": {
            "scenario": traffic.TrafficScenarioConf,
            "vehicle": traffic.TrafficMixConf,
            "detector": DetectorConf,
            "solver": TRAFFIC_SOLVERS,
        },
        "safety": {
            "scenario": safety.SafetyScenarioConf,
            "detector": DetectorConf,
            "solver": SAFETY_SOLVERS,
            "surveillance": sv.SurveillanceConf,
        },
    }


# air resolvers by ``solver.kind`` (optional: an air run without a solver detects only)
AIR_SOLVERS = {"daidalus_bands": "BandsConf", "tcas2": "TCASConf", "plugin": "PluginConf"}
TRAFFIC_SOLVERS = {"traffic_bands": "TrafficBandsConf"}  # optional: a traffic run without one detects only
SAFETY_SOLVERS = {"pilot_degas": "OperatorConf", "pilot_bands": "PilotConf"}  # the ownship's pilot (required)
# air groups that a solver of this kind carries inside itself (composed with ``/<group>@solver``)
CARRIED = {"daidalus_bands": "bands", "tcas2": "tcas", "plugin": "bands"}


def _merge(cls, source, name: str, kind: str):
    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it
    from omegaconf.errors import (
        OmegaConfBaseException,  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it
    )

    _check(isinstance(source, dict), name, source, f"a mapping of {cls.__name__} values (a {name} config group)")
    check_keys(source, cls, name, kind)
    try:
        return OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(cls), source))
    except OmegaConfBaseException as exc:
        key = getattr(exc, "full_key", "") or ""
        msg = (getattr(exc, "msg", None) or str(exc)).splitlines()[0]
        if "missing mandatory value" in msg.lower():
            msg = "missing value (every value lives in the group's YAML; none is defaulted in code)"
        raise ConfigError(f"{name}.{key}: {msg}" if key else f"{name}: {msg}") from None
    except (ValueError, TypeError) as exc:
        raise ConfigError(f"{name}: {' '.join(str(exc).split())[:160]}") from None


def build(cfg) -> Config:
    """Composed DictConfig -> Config whose groups are the kind's dataclasses.

    Every group the kind uses is merged into its schema (types, enums,
    unknown keys, missing values), then range-checked by the kind's
    ``validate_*``; a group the kind does not use must be null.  A problem
    raises ConfigError naming the full key.
    """
    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it

    raw = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    unknown = sorted(set(raw) - {f.name for f in fields(Config)})
    if unknown:
        raise ConfigError(f"{unknown[0]}: unknown key; allowed keys: {', '.join(f.name for f in fields(Config))}")
    scen = raw.get("scenario")
    _check(isinstance(scen, dict), "scenario", scen, "a scenario config group (scenario=NAME)")
    kind = scen.get("kind", "air")
    table = kinds()
    _check(isinstance(kind, str) and kind in table, "scenario.kind", kind, "one of " + ", ".join(table))
    groups = {}
    for name in GROUPS:
        value = raw.get(name)
        cls = table[kind].get(name)
        if cls is None:
            _check(
                value is None,
                name,
                _label(value),
                f"no {name} group for the '{kind}' scenario kind (it takes {', '.join(table[kind])})",
            )
            continue
        if cls is AIR_SOLVERS or cls is TRAFFIC_SOLVERS or cls is SAFETY_SOLVERS:
            if value is None and cls is SAFETY_SOLVERS:
                raise ConfigError(f"{name}: missing; the '{kind}' scenario kind needs a {name} config group")
            if value is None:
                continue
            _check(
                isinstance(value, dict) and isinstance(value.get("kind"), str) and value["kind"] in cls,
                "solver.kind",
                value.get("kind") if isinstance(value, dict) else value,
                "one of " + ", ".join(cls) + f" for the '{kind}' scenario kind",
            )

            module = resolvers if cls is AIR_SOLVERS else traffic if cls is TRAFFIC_SOLVERS else safety
            cls = getattr(module, cls[value["kind"]])
        if value is None and name == "surveillance" and kind == "air":
            continue  # the air kind's DAA sees the true states unless a sensor is named
        if value is None:
            solver = raw.get("solver")
            carried = (
                CARRIED.get(solver.get("kind"))
                if isinstance(solver, dict) and isinstance(solver.get("kind"), str)
                else None
            )
            if name in ("bands", "tcas") and carried == name:
                continue  # carried by the solver
            raise ConfigError(f"{name}: missing; the '{kind}' scenario kind needs a {name} config group")
        groups[name] = _merge(cls, value, name, kind)
    check_keys({k: v for k, v in raw.items() if k in ("cache", "plot", "seed", "limits")}, Config, "", kind)
    seed = raw.get("seed")
    _check(type(seed) is int and 0 <= seed <= MAX_SEED, "seed", seed, f"a whole-number seed >= 0 and <= {MAX_SEED}")
    base = Config(
        seed=seed,
        cache=_merge(CacheConf, raw["cache"], "cache", kind),
        plot=_merge(PlotConf, raw["plot"], "plot", kind),
        limits=_merge(LimitsConf, raw.get("limits"), "limits", kind),
        **{g: groups.get(g) for g in GROUPS},
    )
    for g in GROUPS:
        types_match(getattr(base, g), g)
    finite_everywhere(base, "")
    seeds_non_negative(base, "")
    _check(10 <= base.plot.dpi <= 1200, "plot.dpi", base.plot.dpi, "a resolution in [10, 1200] dots per inch")
    return validate(base)


GROUP_CHECKS = {
    "detector": lambda c, name: validate_detector(c, prefix=name),
    "bands": lambda c, name: resolver_checks.validate_bands(c, prefix=name),
    "tcas": lambda c, name: resolver_checks.validate_tcas(c, prefix=name),
}


def build_group(cfg, name: str):
    """One air group (``detector``, ``bands``, ``tcas``) of a composed DictConfig, merged into its
    schema and range-checked as :func:`build` checks it, without the whole-config checks (the
    scenario's envelope needs OpenAP's performance model): for tools that use that group alone,
    such as ``pipeline.replay.cli``.  Equal to ``build(cfg).<name>`` (tests/configs/test_config.py)."""
    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it

    value = OmegaConf.to_container(cfg[name], resolve=True, enum_to_str=True) if cfg.get(name) is not None else None
    if value is None:
        raise ConfigError(f"{name}: missing; the composed config has no {name} group")
    group = _merge(kinds()["air"][name], value, name, "air")
    types_match(group, name)
    finite_everywhere(group, name)
    GROUP_CHECKS[name](group, name)
    return group


def _label(value):
    return value.get("name", "a group") if isinstance(value, dict) else value


def bands_of(cfg: Config):
    """The band parameters of an air run: the solver's when it is the bands solver, else group ``bands``."""

    return cfg.solver if isinstance(cfg.solver, resolvers.BandsConf) else cfg.bands


def tcas_of(cfg: Config):
    """The TCAS II table of an air run: the solver's when it is TCAS, else group ``tcas``."""

    return cfg.solver if isinstance(cfg.solver, resolvers.TCASConf) else cfg.tcas


def validate(cfg: Config) -> Config:
    """Range checks on a built config object; raises ConfigError."""

    if isinstance(cfg.scenario, ScenarioConf):
        validate_scenario(cfg.scenario)
        validate_vehicle(cfg.vehicle)
        validate_envelope(cfg.scenario, cfg.vehicle, cfg.plot.bands_time_s)
        GROUP_CHECKS["detector"](cfg.detector, "detector")
        if cfg.surveillance is not None:
            _check(
                cfg.detector.kind == DetectorKind.dwc,
                "surveillance",
                cfg.surveillance.name,
                "null with the conflict alert (detector=ca): a sensor feeds the DWC detector",
            )
            surveillance_checks.validate(cfg.surveillance, len(cfg.detector.alerters), step_s=cfg.scenario.dt_s)
        if cfg.solver is not None:
            _check(
                cfg.detector.kind == DetectorKind.dwc,
                "solver",
                cfg.solver.name,
                "a resolver only with the DWC detector (detector=do365; the resolution cost needs WCS)",
            )
            if isinstance(cfg.solver, resolvers.TCASConf):
                resolver_checks.validate_tcas(cfg.solver)
            else:
                resolver_checks.validate_bands(cfg.solver)
            if isinstance(cfg.solver, resolvers.PluginConf):
                resolver_models.plugin_resolver(cfg.solver)  # importable, and has the protocol's methods
        if cfg.bands is not None:
            GROUP_CHECKS["bands"](cfg.bands, "bands")
        if cfg.tcas is not None:
            GROUP_CHECKS["tcas"](cfg.tcas, "tcas")
        resolver_checks.validate_cost(cfg.cost)
        resolver_checks.validate_recover(cfg.recover)
    elif isinstance(cfg.scenario, sea.SeaScenarioConf):
        sea_checks.validate(cfg)
    elif isinstance(cfg.scenario, traffic.TrafficScenarioConf):
        traffic_checks.validate(cfg.scenario)
        traffic_checks.validate_mix(cfg.vehicle)
        if cfg.scenario.flights is None:
            traffic_models.traffic_of(cfg.scenario, cfg.vehicle)  # the speed range against each type's envelope
        if cfg.solver is not None:
            traffic_checks.validate_solver(cfg.solver)
            _check(
                cfg.scenario.flights is None,
                "solver",
                cfg.solver.name,
                "no resolver with scenario.flights (flight-plan traffic is flown as planned; use the generator)",
            )
        validate_detector(cfg.detector)
        _check(
            cfg.detector.kind == DetectorKind.dwc,
            "detector",
            cfg.detector.name,
            "the DWC detector (detector=do365): traffic runs score every aircraft's WCS",
        )
    elif isinstance(cfg.scenario, safety.SafetyScenarioConf):
        safety_checks.validate(cfg.scenario, getattr(cfg.solver, "bands", None))
        safety_checks.validate_pilot(cfg.solver)
        _check(
            cfg.scenario.intruder_equipage.name == "none" or isinstance(cfg.solver, safety.OperatorConf),
            "scenario.intruder_equipage",
            cfg.scenario.intruder_equipage.name,
            "none with solver=pilot_bands (an intruder that responds is flown with solver=pilot_degas)",
        )
        validate_detector(cfg.detector, detection=False)
        _check(
            cfg.detector.kind == DetectorKind.dwc,
            "detector",
            cfg.detector.name,
            "the DWC detector (detector=do365): loss of well clear is the corrective volume",
        )
        _check(
            not cfg.detector.alerting_hysteresis,
            "detector.alerting_hysteresis",
            True,
            "false for the safety kind (its pilot and outcomes use each second's alert level as computed)",
        )

        surveillance_checks.validate(cfg.surveillance, len(cfg.detector.alerters))
    else:
        ground_checks.validate(cfg)
    budget.validate(cfg.limits)
    budget.check(cfg)
    return cfg
