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
    role: Role = Role.intruder
    waypoints: List[WaypointConf] = field(default_factory=list)


@dataclass
class BoxConf:
    lat_min_deg: float = 30.0
    lat_max_deg: float = 38.633333
    lon_min_deg: float = 124.0
    lon_max_deg: float = 133.65


@dataclass
class ScenarioConf:
    name: str = MISSING
    kind: ScenarioKind = ScenarioKind.air
    title: str = ""
    table_number: Optional[int] = None  # thesis table holding the waypoints
    dt_s: float = 1.0
    duration_s: Optional[float] = None  # None: until every aircraft has finished
    max_duration_s: float = 14400.0
    projection: BoxConf = field(default_factory=BoxConf)
    aircraft: List[AircraftConf] = field(default_factory=list)


@dataclass
class VehicleConf:
    name: str = MISSING
    openap_type: str = MISSING
    max_bank_deg: float = 25.0
    max_accel_mps2: float = 0.5
    v_min_kt: Optional[float] = None  # None: from OpenAP
    v_max_kt: Optional[float] = None
    max_climb_fpm: Optional[float] = None
    max_descent_fpm: Optional[float] = None
    ceiling_ft: Optional[float] = None


@dataclass
class LevelConf:
    name: str = MISSING  # Preventive / Corrective / Warning
    score: int = MISSING  # thesis WCS
    severity: str = MISSING  # Caution / Warning
    region: str = MISSING  # DAIDALUS band region NONE / MID / NEAR
    dthr_nmi: float = MISSING
    zthr_ft: float = MISSING
    tthr_s: float = MISSING
    tcoa_s: float = 0.0
    alerting_time_s: float = MISSING
    early_alerting_time_s: float = MISSING
    table1_late_s: Optional[float] = None  # thesis Table 1 values, for the table only
    table1_early_s: Optional[float] = None


@dataclass
class AlerterConf:
    name: str = MISSING
    levels: List[LevelConf] = field(default_factory=list)


@dataclass
class NeighbourConf:
    method: NeighbourMethod = NeighbourMethod.reach
    thesis_cell_nmi: float = 5.0


@dataclass
class CAConf:
    mode: CAMode = CAMode.continuous
    distance_nmi: float = 5.0
    height_ft: float = 1000.0
    horizon_s: float = 300.0
    sample_s: float = 10.0


@dataclass
class DetectorConf:
    name: str = MISSING
    kind: DetectorKind = DetectorKind.dwc
    lookahead_s: float = 180.0
    alerter_index: int = 1  # 1-based index into alerters used by the pipeline
    corrective_level: int = 2
    lowc_score: int = 4
    alerting_hysteresis: bool = False  # M-of-N + persistence on each pair's level series (DAIDALUS conf)
    hysteresis_s: float = 5.0
    persistence_s: float = 4.0
    alerting_m: int = 2
    alerting_n: int = 4
    alerters: List[AlerterConf] = field(default_factory=list)
    ca: CAConf = field(default_factory=CAConf)
    neighbours: NeighbourConf = field(default_factory=NeighbourConf)


@dataclass
class CacheConf:
    enabled: bool = True
    dir: Optional[str] = None  # absolute; None -> <project>/.cache/pipeline; env PIPELINE_CACHE_DIR wins


@dataclass
class PlotConf:
    enabled: bool = True
    dpi: int = 120
    bands_time_s: Optional[float] = None  # air runs: bands at this time (default: first corrective alert)


@dataclass
class Config:
    """Composed experiment.  ``scenario``, ``vehicle``, ``detector`` and
    ``solver`` are typed by the scenario's kind (see :data:`KINDS`) and
    checked in :func:`build`; Hydra only composes them."""

    scenario: Any = MISSING
    vehicle: Any = MISSING
    detector: Any = None
    solver: Any = None
    seed: int = 0
    cache: CacheConf = field(default_factory=CacheConf)
    plot: PlotConf = field(default_factory=PlotConf)
    cost: Any = None  # air resolution: schema_daa.CostConf (group cost/)
    recover: Any = None  # air resolution: schema_daa.RecoverConf


def register() -> None:
    """Root schema plus one schema per group option kind; every group YAML starts
    from its schema (``defaults: [<schema>, _self_]``) so Hydra type-checks
    keys and values while composing."""
    from pipeline import schema_ground as g

    cs = ConfigStore.instance()
    cs.store(name="base_config", node=Config)
    cs.store(group="scenario", name="schema_air", node=ScenarioConf)
    cs.store(group="scenario", name="schema_ground", node=g.GroundScenarioConf)
    cs.store(group="vehicle", name="schema_aircraft", node=VehicleConf)
    cs.store(group="vehicle", name="schema_uav", node=g.UAVConf)
    cs.store(group="detector", name="schema_detector", node=DetectorConf)
    cs.store(group="solver", name="schema_risk_route", node=g.RiskRouteConf)
    from pipeline import schema_sea as sea

    cs.store(group="scenario", name="schema_sea", node=sea.SeaScenarioConf)
    cs.store(group="vehicle", name="schema_usv", node=sea.USVConf)
    cs.store(group="solver", name="schema_nmpc", node=sea.NMPCConf)
    cs.store(group="detector", name="schema_radar", node=sea.RadarConf)
    from pipeline import schema_daa as daa

    cs.store(group="solver", name="schema_bands", node=daa.BandsConf)
    cs.store(group="solver", name="schema_tcas", node=daa.TCASConf)
    cs.store(group="cost", name="schema_cost", node=daa.CostConf)


def _kinds():
    from pipeline import schema_ground, schema_sea

    return {
        "air": {"scenario": ScenarioConf, "vehicle": VehicleConf, "detector": DetectorConf},
        "ground": {"scenario": schema_ground.GroundScenarioConf, "vehicle": schema_ground.UAVConf,
                   "solver": schema_ground.RiskRouteConf},
        "sea": {"scenario": schema_sea.SeaScenarioConf, "vehicle": schema_sea.USVConf,
                "solver": schema_sea.NMPCConf, "detector": schema_sea.RadarConf},
    }


# default group options of each kind, used when the composed group is the air default
KIND_DEFAULTS = {
    "ground": {"vehicle": "talon_3p75kg", "solver": "risk_route"},
    "sea": {"vehicle": "usv_abdelaal", "solver": "nmpc_colregs", "detector": "pdaf_radar"},
}
AIR_DEFAULTS = {"vehicle": "b788", "detector": "do365", "solver": None}


def _kind_default(group: str, option: str):
    """A group option file of conf/, without its Hydra defaults list."""
    from pathlib import Path

    from omegaconf import OmegaConf

    data = OmegaConf.load(Path(__file__).resolve().parent.parent / "conf" / group / f"{option}.yaml")
    data.pop("defaults", None)
    return data


def build(cfg) -> Config:
    """Composed DictConfig -> Config whose groups are the kind's dataclasses.

    Every group the kind uses is merged into its schema (types, enums,
    unknown keys, missing values), then range-checked by the kind's
    ``validate_*``; a problem raises ConfigError naming the full key.
    """
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    raw = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    check_keys({k: v for k, v in raw.items() if k in ("cache", "plot", "seed")}, Config)
    from pipeline import schema_daa

    for key, cls in (("cost", schema_daa.CostConf), ("recover", schema_daa.RecoverConf)):
        if isinstance(raw.get(key), dict):
            check_keys(raw[key], cls, key)
    unknown = sorted(set(raw) - {f.name for f in fields(Config)})
    if unknown:
        raise ConfigError(f"{unknown[0]}: unknown key; allowed keys: {', '.join(f.name for f in fields(Config))}")
    scen = raw.get("scenario") or {}
    kind = scen.get("kind", "air") if isinstance(scen, dict) else "air"
    kinds = _kinds()
    _check(kind in kinds, "scenario.kind", kind, "one of " + ", ".join(kinds))
    groups = {}
    for name, cls in kinds[kind].items():
        current = raw.get(name)
        current_name = current.get("name") if isinstance(current, dict) else None
        source = cfg[name]
        if name in KIND_DEFAULTS.get(kind, {}) and current_name == AIR_DEFAULTS.get(name):
            source = _kind_default(name, KIND_DEFAULTS[kind][name])  # the kind's own default option
            raw[name] = OmegaConf.to_container(source)
        if raw.get(name) is None:
            raise ConfigError(f"{name}: missing; the '{kind}' scenario kind needs a {name} config group")
        check_keys(raw[name], cls, name)
        try:
            groups[name] = OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(cls), source))
        except OmegaConfBaseException as exc:
            key = getattr(exc, "full_key", "") or ""
            msg = (getattr(exc, "msg", None) or str(exc)).splitlines()[0]
            raise ConfigError(f"{name}.{key}: {msg}" if key else f"{name}: {msg}") from None
    if kind == "air" and isinstance(raw.get("solver"), dict):
        groups["solver"] = _air_solver(raw["solver"], cfg["solver"])
    try:
        base = Config(
            scenario=groups.get("scenario"), vehicle=groups.get("vehicle"), detector=groups.get("detector"),
            solver=groups.get("solver"), seed=int(raw.get("seed", 0)),
            cache=OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(CacheConf), cfg.get("cache") or {})),
            plot=OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(PlotConf), cfg.get("plot") or {})),
            cost=OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(schema_daa.CostConf),
                                                     cfg.get("cost") or {})),
            recover=OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(schema_daa.RecoverConf),
                                                        cfg.get("recover") or {})),
        )
    except OmegaConfBaseException as exc:
        raise ConfigError(f"{getattr(exc, 'full_key', '')}: {(getattr(exc, 'msg', None) or str(exc)).splitlines()[0]}") from None
    return validate(base)


def _air_solver(raw_solver: dict, source):
    """The airspace resolver config: DAIDALUS bands or TCAS II, chosen by its ``kind``."""
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    from pipeline import schema_daa

    classes = {"daidalus_bands": schema_daa.BandsConf, "tcas2": schema_daa.TCASConf}
    kind = raw_solver.get("kind")
    _check(kind in classes, "solver.kind", kind, "one of " + ", ".join(classes))
    check_keys(raw_solver, classes[kind], "solver")
    try:
        return OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(classes[kind]), source))
    except OmegaConfBaseException as exc:
        key = getattr(exc, "full_key", "") or ""
        raise ConfigError(f"solver.{key}: {(getattr(exc, 'msg', None) or str(exc)).splitlines()[0]}") from None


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
        schema_daa.validate_cost(cfg.cost)
        schema_daa.validate_recover(cfg.recover)
    elif isinstance(cfg.scenario, schema_sea.SeaScenarioConf):
        schema_sea.validate(cfg)
    else:
        schema_ground.validate(cfg)
    return cfg


def check_keys(data, cls, path=""):
    """Reject keys that the schema does not define (also ones added with ``+``)."""
    if not (isinstance(data, dict) and is_dataclass(cls)):
        return
    hints = get_type_hints(cls)
    names = [f.name for f in fields(cls)]
    for key, value in data.items():
        where = f"{path}.{key}" if path else str(key)
        if key not in names:
            raise ConfigError(f"{where}: unknown key; allowed keys: {', '.join(names)}")
        hint = hints[key]
        args = [a for a in get_args(hint) if a is not type(None)]
        if is_dataclass(hint):
            check_keys(value, hint, where)
        elif get_origin(hint) in (list, List) and args and is_dataclass(args[0]) and isinstance(value, list):
            for i, item in enumerate(value):
                check_keys(item, args[0], f"{where}[{i}]")
        elif args and is_dataclass(args[0]):
            check_keys(value, args[0], where)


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
