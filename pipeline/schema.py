"""Config schema (structured configs in Hydra's ConfigStore) and the unit boundary.

YAML files speak the documents' units; every field name carries its unit.
Hydra checks keys and types while composing; :func:`validate` checks ranges
and cross-field rules before any stage runs, naming the field's full path.
The ``*_si`` helpers at the bottom are the one place where config units are
converted to the SI values that ``models`` use.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields, is_dataclass
from enum import Enum
from typing import Any, List, Optional, get_args, get_origin, get_type_hints

import numpy as np
from hydra.core.config_store import ConfigStore
from omegaconf import MISSING

from models import units as u
from models.aircraft import Performance, available_types, from_openap
from models.geo import Box
from models.wellclear import Alerter, WCVThresholds
from pipeline.checks import expect as _check
from pipeline.checks import non_negative as _non_negative
from pipeline.checks import optional_positive as _optional_positive
from pipeline.checks import positive as _positive
from pipeline.errors import ConfigError


class ScenarioKind(Enum):
    air = "air"


class Role(Enum):
    ownship = "ownship"
    intruder = "intruder"


class DetectorKind(Enum):
    dwc = "dwc"  # DO-365 DAA Well Clear, DAIDALUS semantics
    ca = "ca"  # thesis' conflict alert (cylinder CPA criterion)


class NeighbourMethod(Enum):
    reach = "reach"  # grid whose neighbourhood covers the detection reach (exact)
    thesis = "thesis"  # thesis' literal grid: fixed cells, adjacent cells only
    brute = "brute"  # all pairs


class CAMode(Enum):
    continuous = "continuous"  # exact CPA inside (R, H) within the horizon
    sampled = "sampled"  # thesis' HiTL form: samples every sample_s over the horizon


@dataclass
class WaypointConf:
    lat_deg: float = MISSING
    lon_deg: float = MISSING
    alt_ft: float = MISSING
    track_deg: float = MISSING
    tas_kt: float = MISSING


@dataclass
class AircraftConf:
    id: str = MISSING
    role: Role = MISSING
    waypoints: List[WaypointConf] = MISSING


@dataclass
class BoxConf:
    lat_min_deg: float = MISSING
    lat_max_deg: float = MISSING
    lon_min_deg: float = MISSING
    lon_max_deg: float = MISSING


@dataclass
class TablesConf:
    """Which document tables a scenario reproduces (names and titles of its table files)."""

    doc: str = MISSING  # thesis
    label: str = MISSING  # the document's name of the case, e.g. case1
    waypoints: int = MISSING  # table number of the waypoint table
    costs: int = MISSING  # table number of the resolution cost table (solver=daidalus_bands)


@dataclass
class ScenarioConf:
    name: str = MISSING
    kind: ScenarioKind = MISSING
    title: str = MISSING
    tables: Optional[TablesConf] = MISSING  # None: tables named by the scenario's own name
    dt_s: float = MISSING
    duration_s: Optional[float] = MISSING  # None: until every aircraft has finished
    max_duration_s: float = MISSING
    projection: BoxConf = MISSING
    aircraft: List[AircraftConf] = MISSING


@dataclass
class VehicleConf:
    name: str = MISSING
    openap_type: str = MISSING
    max_bank_deg: float = MISSING
    max_accel_mps2: float = MISSING
    v_min_kt: Optional[float] = MISSING  # None: from OpenAP
    v_max_kt: Optional[float] = MISSING
    max_climb_fpm: Optional[float] = MISSING
    max_descent_fpm: Optional[float] = MISSING
    ceiling_ft: Optional[float] = MISSING


@dataclass
class LevelConf:
    name: str = MISSING  # Preventive / Corrective / Warning
    score: int = MISSING  # thesis WCS
    severity: str = MISSING  # Caution / Warning
    region: str = MISSING  # DAIDALUS band region NONE / MID / NEAR
    dthr_nmi: float = MISSING
    zthr_ft: float = MISSING
    tthr_s: float = MISSING
    tcoa_s: float = MISSING
    alerting_time_s: float = MISSING
    early_alerting_time_s: float = MISSING
    table1_late_s: Optional[float] = MISSING  # thesis Table 1 values, for the table only
    table1_early_s: Optional[float] = MISSING


@dataclass
class AlerterConf:
    name: str = MISSING
    levels: List[LevelConf] = MISSING


@dataclass
class NeighbourConf:
    method: NeighbourMethod = MISSING
    thesis_cell_nmi: float = MISSING


@dataclass
class CAConf:
    mode: CAMode = MISSING
    distance_nmi: float = MISSING
    height_ft: float = MISSING
    horizon_s: float = MISSING
    sample_s: float = MISSING


@dataclass
class DetectorConf:
    name: str = MISSING
    kind: DetectorKind = MISSING
    lookahead_s: float = MISSING
    alerter_index: int = MISSING  # 1-based index into alerters used by the pipeline
    corrective_level: int = MISSING
    lowc_score: int = MISSING
    alerting_hysteresis: bool = MISSING  # M-of-N + persistence on each pair's level series (DAIDALUS conf)
    hysteresis_s: float = MISSING
    persistence_s: float = MISSING
    alerting_m: int = MISSING
    alerting_n: int = MISSING
    alerters: List[AlerterConf] = MISSING
    ca: Optional[CAConf] = MISSING  # detector=ca
    neighbours: NeighbourConf = MISSING


@dataclass
class CacheConf:
    enabled: bool = MISSING
    dir: Optional[str] = MISSING  # absolute; None -> <project>/.cache/pipeline; env PIPELINE_CACHE_DIR wins


@dataclass
class PlotConf:
    enabled: bool = MISSING
    dpi: int = MISSING
    bands_time_s: Optional[float] = MISSING  # air runs: bands at this time (default: first corrective alert)


@dataclass
class Config:
    """Composed experiment.  The groups are typed by the scenario's kind (see
    :func:`kinds`) and checked in :func:`build`; Hydra composes them, each
    kind choosing its own options in ``conf/kind/<kind>.yaml``."""

    scenario: Any = MISSING
    vehicle: Any = MISSING
    detector: Any = None
    bands: Any = None  # air: guidance band parameters (schema_daa.BandsParamsConf)
    tcas: Any = None  # air: TCAS II table for Tables 2-3 (schema_daa.TCASTableConf)
    solver: Any = None
    cost: Any = None  # air resolution: schema_daa.CostConf (group cost/)
    recover: Any = None  # air resolution: schema_daa.RecoverConf (group recover/)
    seed: int = MISSING
    cache: CacheConf = MISSING
    plot: PlotConf = MISSING


GROUPS = ("scenario", "vehicle", "detector", "bands", "tcas", "solver", "cost", "recover")


def register() -> None:
    """Root schema plus one schema per group option kind; every group YAML starts
    from its schema (``defaults: [<schema>, _self_]``) so Hydra type-checks
    keys and values while composing."""
    from pipeline import schema_daa as daa
    from pipeline import schema_ground as g
    from pipeline import schema_sea as sea

    cs = ConfigStore.instance()
    cs.store(name="base_config", node=Config)
    for group, name, node in (
            ("scenario", "schema_air", ScenarioConf), ("scenario", "schema_ground", g.GroundScenarioConf),
            ("scenario", "schema_sea", sea.SeaScenarioConf),
            ("vehicle", "schema_aircraft", VehicleConf), ("vehicle", "schema_uav", g.UAVConf),
            ("vehicle", "schema_usv", sea.USVConf),
            ("detector", "schema_detector", DetectorConf), ("detector", "schema_radar", sea.RadarConf),
            ("solver", "schema_risk_route", g.RiskRouteConf), ("solver", "schema_nmpc", sea.NMPCConf),
            ("solver", "schema_bands", daa.BandsConf), ("solver", "schema_tcas", daa.TCASConf),
            ("cost", "schema_cost", daa.CostConf), ("recover", "schema_recover", daa.RecoverConf)):
        cs.store(group=group, name=name, node=node)


def kinds() -> dict:
    """The groups each scenario kind takes, with their schema; a group absent here must be null."""
    from pipeline import schema_daa as daa
    from pipeline import schema_ground as g
    from pipeline import schema_sea as sea

    return {
        "air": {"scenario": ScenarioConf, "vehicle": VehicleConf, "detector": DetectorConf,
                "bands": daa.BandsParamsConf, "tcas": daa.TCASTableConf, "cost": daa.CostConf,
                "recover": daa.RecoverConf, "solver": AIR_SOLVERS},
        "ground": {"scenario": g.GroundScenarioConf, "vehicle": g.UAVConf, "solver": g.RiskRouteConf},
        "sea": {"scenario": sea.SeaScenarioConf, "vehicle": sea.USVConf, "solver": sea.NMPCConf,
                "detector": sea.RadarConf},
    }


# air resolvers by ``solver.kind`` (optional: an air run without a solver detects only)
AIR_SOLVERS = {"daidalus_bands": "BandsConf", "tcas2": "TCASConf"}
# air groups that a solver of this kind carries inside itself (composed with ``/<group>@solver``)
CARRIED = {"daidalus_bands": "bands", "tcas2": "tcas"}


def _merge(cls, source, name: str, kind: str):
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    check_keys(source, cls, name, kind)
    try:
        return OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(cls), source))
    except OmegaConfBaseException as exc:
        key = getattr(exc, "full_key", "") or ""
        msg = (getattr(exc, "msg", None) or str(exc)).splitlines()[0]
        if "missing mandatory value" in msg.lower():
            msg = "missing value (every value lives in the group's YAML; none is defaulted in code)"
        raise ConfigError(f"{name}.{key}: {msg}" if key else f"{name}: {msg}") from None


def build(cfg) -> Config:
    """Composed DictConfig -> Config whose groups are the kind's dataclasses.

    Every group the kind uses is merged into its schema (types, enums,
    unknown keys, missing values), then range-checked by the kind's
    ``validate_*``; a group the kind does not use must be null.  A problem
    raises ConfigError naming the full key.
    """
    from omegaconf import OmegaConf

    from pipeline import schema_daa

    raw = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    unknown = sorted(set(raw) - {f.name for f in fields(Config)})
    if unknown:
        raise ConfigError(f"{unknown[0]}: unknown key; allowed keys: {', '.join(f.name for f in fields(Config))}")
    scen = raw.get("scenario")
    _check(isinstance(scen, dict), "scenario", scen, "a scenario config group (scenario=NAME)")
    kind = scen.get("kind", "air")
    table = kinds()
    _check(kind in table, "scenario.kind", kind, "one of " + ", ".join(table))
    groups = {}
    for name in GROUPS:
        value = raw.get(name)
        cls = table[kind].get(name)
        if cls is None:
            _check(value is None, name, _label(value), f"no {name} group for the '{kind}' scenario kind "
                   f"(it takes {', '.join(table[kind])})")
            continue
        if cls is AIR_SOLVERS:
            if value is None:
                continue
            _check(isinstance(value, dict) and value.get("kind") in AIR_SOLVERS, "solver.kind",
                   value.get("kind") if isinstance(value, dict) else value,
                   "one of " + ", ".join(AIR_SOLVERS) + " for the 'air' scenario kind")
            cls = getattr(schema_daa, AIR_SOLVERS[value["kind"]])
        if value is None:
            if name in ("bands", "tcas") and CARRIED.get((raw.get("solver") or {}).get("kind")) == name:
                continue  # carried by the solver
            raise ConfigError(f"{name}: missing; the '{kind}' scenario kind needs a {name} config group")
        groups[name] = _merge(cls, value, name, kind)
    check_keys({k: v for k, v in raw.items() if k in ("cache", "plot", "seed")}, Config, "", kind)
    base = Config(seed=int(raw["seed"]), cache=_merge(CacheConf, raw["cache"], "cache", kind),
                  plot=_merge(PlotConf, raw["plot"], "plot", kind),
                  **{g: groups.get(g) for g in GROUPS})
    return validate(base)


def _label(value):
    return value.get("name", "a group") if isinstance(value, dict) else value


def bands_of(cfg: Config):
    """The band parameters of an air run: the solver's when it is the bands solver, else group ``bands``."""
    from pipeline import schema_daa

    return cfg.solver if isinstance(cfg.solver, schema_daa.BandsConf) else cfg.bands


def tcas_of(cfg: Config):
    """The TCAS II table of an air run: the solver's when it is TCAS, else group ``tcas``."""
    from pipeline import schema_daa

    return cfg.solver if isinstance(cfg.solver, schema_daa.TCASConf) else cfg.tcas


# --------------------------------------------------------------------------
# range and cross-field checks


def validate_scenario(sc: ScenarioConf, prefix="scenario"):
    _positive(f"{prefix}.dt_s", sc.dt_s)
    _optional_positive(f"{prefix}.duration_s", sc.duration_s)
    _positive(f"{prefix}.max_duration_s", sc.max_duration_s)
    b = sc.projection
    _check(-90 <= b.lat_min_deg < b.lat_max_deg <= 90, f"{prefix}.projection", (b.lat_min_deg, b.lat_max_deg),
           "-90 <= lat_min_deg < lat_max_deg <= 90")
    _check(-180 <= b.lon_min_deg < b.lon_max_deg <= 180, f"{prefix}.projection", (b.lon_min_deg, b.lon_max_deg),
           "-180 <= lon_min_deg < lon_max_deg <= 180")
    _check(len(sc.aircraft) >= 2, f"{prefix}.aircraft", len(sc.aircraft), "at least two aircraft")
    ids = [a.id for a in sc.aircraft]
    _check(len(set(ids)) == len(ids), f"{prefix}.aircraft", ids, "unique aircraft ids")
    owners = [a.id for a in sc.aircraft if a.role == Role.ownship]
    _check(len(owners) <= 1, f"{prefix}.aircraft", owners, "at most one aircraft with role ownship")
    for i, ac in enumerate(sc.aircraft):
        p = f"{prefix}.aircraft[{i}]"
        _check(len(ac.waypoints) >= 2, f"{p}.waypoints", len(ac.waypoints), "a route of at least two waypoints")
        for j, wp in enumerate(ac.waypoints):
            q = f"{p}.waypoints[{j}]"
            _check(-90 <= wp.lat_deg <= 90, f"{q}.lat_deg", wp.lat_deg, "a latitude in [-90, 90] deg")
            _check(-180 <= wp.lon_deg <= 180, f"{q}.lon_deg", wp.lon_deg, "a longitude in [-180, 180] deg")
            _check(-2000 <= wp.alt_ft <= 60000, f"{q}.alt_ft", wp.alt_ft, "an altitude in [-2000, 60000] ft")
            _check(0 <= wp.track_deg <= 360, f"{q}.track_deg", wp.track_deg, "a track in [0, 360] deg")
            _positive(f"{q}.tas_kt", wp.tas_kt)
        lat = [w.lat_deg for w in ac.waypoints]
        lon = [w.lon_deg for w in ac.waypoints]
        moves = np.hypot(np.diff(lat), np.diff(lon))
        _check(bool(np.all(moves > 0)), f"{p}.waypoints", "repeated position", "consecutive waypoints at different positions")


def validate_vehicle(v: VehicleConf, prefix="vehicle"):
    types = available_types()
    _check(v.openap_type.lower() in types, f"{prefix}.openap_type", v.openap_type,
           "an OpenAP aircraft type, one of " + ", ".join(types))
    _check(0 < v.max_bank_deg < 90, f"{prefix}.max_bank_deg", v.max_bank_deg, "a bank angle in (0, 90) deg")
    _positive(f"{prefix}.max_accel_mps2", v.max_accel_mps2)
    for name in ("v_min_kt", "v_max_kt", "max_climb_fpm", "max_descent_fpm", "ceiling_ft"):
        _optional_positive(f"{prefix}.{name}", getattr(v, name))
    if v.v_min_kt is not None and v.v_max_kt is not None:
        _check(v.v_min_kt < v.v_max_kt, f"{prefix}.v_min_kt", v.v_min_kt, f"less than v_max_kt ({v.v_max_kt})")


def validate_detector(d: DetectorConf, prefix="detector"):
    _positive(f"{prefix}.lookahead_s", d.lookahead_s)
    _non_negative(f"{prefix}.hysteresis_s", d.hysteresis_s)
    _non_negative(f"{prefix}.persistence_s", d.persistence_s)
    _check(1 <= d.alerting_m <= d.alerting_n, f"{prefix}.alerting_m", d.alerting_m,
           f"an M with 1 <= M <= alerting_n ({d.alerting_n})")
    if d.kind == DetectorKind.dwc:
        _check(len(d.alerters) >= 1, f"{prefix}.alerters", len(d.alerters), "at least one alerter")
        _check(1 <= d.alerter_index <= len(d.alerters), f"{prefix}.alerter_index", d.alerter_index,
               f"an index in [1, {len(d.alerters)}]")
        for a, al in enumerate(d.alerters):
            _check(len(al.levels) >= 1, f"{prefix}.alerters[{a}].levels", 0, "at least one level")
            _check(1 <= d.corrective_level <= len(al.levels), f"{prefix}.corrective_level", d.corrective_level,
                   f"a level in [1, {len(al.levels)}]")
            for k, lv in enumerate(al.levels):
                p = f"{prefix}.alerters[{a}].levels[{k}]"
                _positive(f"{p}.dthr_nmi", lv.dthr_nmi)
                _positive(f"{p}.zthr_ft", lv.zthr_ft)
                _non_negative(f"{p}.tthr_s", lv.tthr_s)
                _non_negative(f"{p}.tcoa_s", lv.tcoa_s)
                _positive(f"{p}.alerting_time_s", lv.alerting_time_s)
                _positive(f"{p}.early_alerting_time_s", lv.early_alerting_time_s)
                _check(lv.region in ("NONE", "FAR", "MID", "NEAR"), f"{p}.region", lv.region,
                       "one of NONE, FAR, MID, NEAR")
    _check(d.ca is not None or d.kind != DetectorKind.ca, f"{prefix}.ca", None, "the conflict-alert parameters")
    if d.ca is not None:
        ca = d.ca
        _positive(f"{prefix}.ca.distance_nmi", ca.distance_nmi)
        _positive(f"{prefix}.ca.height_ft", ca.height_ft)
        _positive(f"{prefix}.ca.horizon_s", ca.horizon_s)
        _positive(f"{prefix}.ca.sample_s", ca.sample_s)
    _positive(f"{prefix}.neighbours.thesis_cell_nmi", d.neighbours.thesis_cell_nmi)


def validate(cfg: Config) -> Config:
    """Range checks on a built config object; raises ConfigError."""
    from pipeline import schema_daa, schema_ground, schema_sea

    if isinstance(cfg.scenario, ScenarioConf):
        validate_scenario(cfg.scenario)
        validate_vehicle(cfg.vehicle)
        validate_detector(cfg.detector)
        if cfg.solver is not None:
            _check(cfg.detector.kind == DetectorKind.dwc, "solver", cfg.solver.name,
                   "a resolver only with the DWC detector (detector=do365; the resolution cost needs WCS)")
            if isinstance(cfg.solver, schema_daa.TCASConf):
                schema_daa.validate_tcas(cfg.solver)
            else:
                schema_daa.validate_bands(cfg.solver)
        if cfg.bands is not None:
            schema_daa.validate_bands(cfg.bands, prefix="bands")
        if cfg.tcas is not None:
            schema_daa.validate_tcas(cfg.tcas, prefix="tcas")
        schema_daa.validate_cost(cfg.cost)
        schema_daa.validate_recover(cfg.recover)
    elif isinstance(cfg.scenario, schema_sea.SeaScenarioConf):
        schema_sea.validate(cfg)
    else:
        schema_ground.validate(cfg)
    return cfg


def check_keys(data, cls, path="", kind=None):
    """Reject keys that the schema does not define (also ones added with ``+``)."""
    if not (isinstance(data, dict) and is_dataclass(cls)):
        return
    hints = get_type_hints(cls)
    names = [f.name for f in fields(cls)]
    for key, value in data.items():
        where = f"{path}.{key}" if path else str(key)
        if key not in names:
            of = f" of the '{kind}' scenario kind's {cls.__name__}" if kind else ""
            raise ConfigError(f"{where}: unknown key{of}; allowed keys: {', '.join(names)}")
        hint = hints[key]
        args = [a for a in get_args(hint) if a is not type(None)]
        if is_dataclass(hint):
            check_keys(value, hint, where, kind)
        elif get_origin(hint) in (list, List) and args and is_dataclass(args[0]) and isinstance(value, list):
            for i, item in enumerate(value):
                check_keys(item, args[0], f"{where}[{i}]", kind)
        elif args and is_dataclass(args[0]):
            check_keys(value, args[0], where, kind)


def allowed_keys(node) -> list[str]:
    """Field names of a schema dataclass (for error messages)."""
    return [f.name for f in fields(node)] if is_dataclass(node) else []


# --------------------------------------------------------------------------
# the unit boundary: config (documents' units) -> models (SI)


def box_of(sc: ScenarioConf) -> Box:
    b = sc.projection
    return Box(b.lat_min_deg, b.lat_max_deg, b.lon_min_deg, b.lon_max_deg)


def performance_of(v: VehicleConf) -> Performance:
    def conv(value, factor):
        return None if value is None else value * factor

    return from_openap(
        v.openap_type,
        max_bank=v.max_bank_deg * u.DEG,
        max_accel=v.max_accel_mps2,
        v_min_tas=conv(v.v_min_kt, u.KT),
        v_max_tas=conv(v.v_max_kt, u.KT),
        max_climb=conv(v.max_climb_fpm, u.FPM),
        max_descent=conv(v.max_descent_fpm, u.FPM),
        ceiling=conv(v.ceiling_ft, u.FT),
    )


def thresholds_of(lv: LevelConf) -> WCVThresholds:
    return WCVThresholds(
        dthr=lv.dthr_nmi * u.NMI,
        zthr=lv.zthr_ft * u.FT,
        tthr=float(lv.tthr_s),
        tcoa=float(lv.tcoa_s),
        alerting_time=float(lv.alerting_time_s),
        early_alerting_time=float(lv.early_alerting_time_s),
        region=lv.region,
    )


def alerter_of(d: DetectorConf, index: Optional[int] = None) -> Alerter:
    """SI alerter for the 1-based alerter index (default: the pipeline's)."""
    al = d.alerters[(index or d.alerter_index) - 1]
    return Alerter(levels=tuple(thresholds_of(lv) for lv in al.levels), lookahead=float(d.lookahead_s),
                   corrective_level=d.corrective_level)
