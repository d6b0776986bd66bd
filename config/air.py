"""Config schema of the ``air`` scenario kind (docs/models.md A): scenario, vehicle and detector groups,
their range checks, and the one place where their document units become the SI objects of
``models`` (:func:`box_of`, :func:`performance_of`, :func:`alerter_of`).

YAML files speak the documents' units; every field name carries its unit.  Every value lives in
the group YAML files; the dataclasses hold types only (``MISSING``).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import List, Optional

import numpy as np
from omegaconf import MISSING

from config.checks import expect as _check
from config.checks import non_negative as _non_negative
from config.checks import optional_positive as _optional_positive
from config.checks import positive as _positive
from models import units as u
from models.air.aircraft import Performance, available_types, from_openap
from models.air.detection import AlertFilter, CACriterion, DetectorParams
from models.air.plan import FlightPlans
from models.air.sensor_uncertainty import SUMScores
from models.air.wellclear import Alerter, WCVThresholds
from models.geo import Box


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
class WindConf:
    """A constant wind over the whole scenario (the same for every aircraft)."""

    speed_kt: float = MISSING
    from_deg: float = MISSING  # where it blows from, clockwise from true north (meteorological)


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
    wind: WindConf = MISSING  # speed 0: still air (ground track = heading, ground speed = TAS)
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
class SUMConf:
    """DAIDALUS WCV_TAUMOD_SUM z-scores (its configuration keys without the units suffix)."""

    h_pos_z_score: float = MISSING
    h_vel_z_score_min: float = MISSING
    h_vel_z_score_max: float = MISSING
    h_vel_z_distance_nmi: float = MISSING
    v_pos_z_score: float = MISSING
    v_vel_z_score: float = MISSING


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
    sum: Optional[SUMConf] = MISSING  # sensor uncertainty mitigation: every level's detector is WCV_TAUMOD_SUM


# --------------------------------------------------------------------------
# range and cross-field checks


def validate_scenario(sc: ScenarioConf, prefix="scenario"):
    _positive(f"{prefix}.dt_s", sc.dt_s)
    _optional_positive(f"{prefix}.duration_s", sc.duration_s)
    _positive(f"{prefix}.max_duration_s", sc.max_duration_s)
    b = sc.projection
    _check(
        -90 <= b.lat_min_deg < b.lat_max_deg <= 90,
        f"{prefix}.projection",
        (b.lat_min_deg, b.lat_max_deg),
        "-90 <= lat_min_deg < lat_max_deg <= 90",
    )
    _check(
        -180 <= b.lon_min_deg < b.lon_max_deg <= 180,
        f"{prefix}.projection",
        (b.lon_min_deg, b.lon_max_deg),
        "-180 <= lon_min_deg < lon_max_deg <= 180",
    )
    _check(0 <= sc.wind.speed_kt <= 300, f"{prefix}.wind.speed_kt", sc.wind.speed_kt, "a wind speed in [0, 300] kt")
    _check(0 <= sc.wind.from_deg <= 360, f"{prefix}.wind.from_deg", sc.wind.from_deg, "a direction in [0, 360] deg")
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
        _check(
            bool(np.all(moves > 0)),
            f"{p}.waypoints",
            "repeated position",
            "consecutive waypoints at different positions",
        )
    # a wind at or above an airspeed stalls that aircraft's progress: it never reaches its waypoint and
    # the run would end at max_duration_s with nothing detected
    slowest = min((wp.tas_kt, i, j) for i, ac in enumerate(sc.aircraft) for j, wp in enumerate(ac.waypoints))
    _check(
        sc.wind.speed_kt < slowest[0],
        f"{prefix}.wind.speed_kt",
        sc.wind.speed_kt,
        f"a wind slower than every true airspeed of the flight plans (the slowest: {slowest[0]:g} kt, "
        f"{prefix}.aircraft[{slowest[1]}].waypoints[{slowest[2]}])",
    )


MAX_DT_S = 5.0  # s: the 1 s DAA steps and bank-limited turns of the thesis' FTS; coarser steps skip losses


def validate_envelope(sc: ScenarioConf, v: VehicleConf, bands_time_s=None):
    """Physical plausibility of the scenario for its vehicle: the time step against the dynamics,
    waypoints inside the projection box, below the ceiling and at airspeeds the vehicle can fly."""
    _check(
        sc.dt_s <= MAX_DT_S,
        "scenario.dt_s",
        sc.dt_s,
        f"a step of at most {MAX_DT_S:g} s (DAA alerting and the turn dynamics are resolved per step)",
    )
    b = sc.projection
    perf = performance_of(v)
    for i, ac in enumerate(sc.aircraft):
        for j, wp in enumerate(ac.waypoints):
            q = f"scenario.aircraft[{i}].waypoints[{j}]"
            _check(
                b.lat_min_deg <= wp.lat_deg <= b.lat_max_deg and b.lon_min_deg <= wp.lon_deg <= b.lon_max_deg,
                q,
                (wp.lat_deg, wp.lon_deg),
                f"a position inside scenario.projection ({b.lat_min_deg}..{b.lat_max_deg} N, "
                f"{b.lon_min_deg}..{b.lon_max_deg} E)",
            )
            _check(
                wp.alt_ft * u.FT <= perf.ceiling + 1e-6,
                f"{q}.alt_ft",
                wp.alt_ft,
                f"at most the {v.name} ceiling ({perf.ceiling / u.FT:.0f} ft)",
            )
            vmin, vmax = (float(x) for x in perf.speed_limits(max(wp.alt_ft, 0.0) * u.FT))
            _check(
                0.5 * vmin <= wp.tas_kt * u.KT <= 1.2 * vmax,
                f"{q}.tas_kt",
                wp.tas_kt,
                f"a true airspeed the {v.name} can fly at {wp.alt_ft:g} ft ({0.5 * vmin / u.KT:.0f}-"
                f"{1.2 * vmax / u.KT:.0f} kt: half the minimum to 1.2 x the maximum)",
            )
    if bands_time_s is not None:
        end = sc.duration_s if sc.duration_s is not None else sc.max_duration_s
        _check(0 <= bands_time_s <= end, "plot.bands_time_s", bands_time_s, f"a time in [0, {end:g}] s of the run")


def validate_vehicle(v: VehicleConf, prefix="vehicle"):
    types = available_types()
    _check(
        v.openap_type.lower() in types,
        f"{prefix}.openap_type",
        v.openap_type,
        "an OpenAP aircraft type, one of " + ", ".join(types),
    )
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
    _check(
        1 <= d.alerting_m <= d.alerting_n,
        f"{prefix}.alerting_m",
        d.alerting_m,
        f"an M with 1 <= M <= alerting_n ({d.alerting_n})",
    )
    if d.kind == DetectorKind.dwc:
        _check(len(d.alerters) >= 1, f"{prefix}.alerters", len(d.alerters), "at least one alerter")
        _check(
            1 <= d.alerter_index <= len(d.alerters),
            f"{prefix}.alerter_index",
            d.alerter_index,
            f"an index in [1, {len(d.alerters)}]",
        )
        for a, al in enumerate(d.alerters):
            _check(len(al.levels) >= 1, f"{prefix}.alerters[{a}].levels", 0, "at least one level")
            _check(
                1 <= d.corrective_level <= len(al.levels),
                f"{prefix}.corrective_level",
                d.corrective_level,
                f"a level in [1, {len(al.levels)}]",
            )
            for k, lv in enumerate(al.levels):
                p = f"{prefix}.alerters[{a}].levels[{k}]"
                _positive(f"{p}.dthr_nmi", lv.dthr_nmi)
                _positive(f"{p}.zthr_ft", lv.zthr_ft)
                _non_negative(f"{p}.tthr_s", lv.tthr_s)
                _non_negative(f"{p}.tcoa_s", lv.tcoa_s)
                _positive(f"{p}.alerting_time_s", lv.alerting_time_s)
                _positive(f"{p}.early_alerting_time_s", lv.early_alerting_time_s)
                _check(
                    lv.region in ("NONE", "FAR", "MID", "NEAR"), f"{p}.region", lv.region, "one of NONE, FAR, MID, NEAR"
                )
    _check(d.ca is not None or d.kind != DetectorKind.ca, f"{prefix}.ca", None, "the conflict-alert parameters")
    if d.ca is not None:
        ca = d.ca
        _positive(f"{prefix}.ca.distance_nmi", ca.distance_nmi)
        _positive(f"{prefix}.ca.height_ft", ca.height_ft)
        _positive(f"{prefix}.ca.horizon_s", ca.horizon_s)
        _positive(f"{prefix}.ca.sample_s", ca.sample_s)
    _positive(f"{prefix}.neighbours.thesis_cell_nmi", d.neighbours.thesis_cell_nmi)
    if d.sum is not None:
        _check(
            d.kind == DetectorKind.dwc,
            f"{prefix}.sum",
            "set",
            "null with a detector of kind ca (SUM is a DWC detector)",
        )
        for key in ("h_pos_z_score", "h_vel_z_score_min", "h_vel_z_score_max", "v_pos_z_score", "v_vel_z_score"):
            z = getattr(d.sum, key)
            _check(0.0 <= z <= 10.0, f"{prefix}.sum.{key}", z, "a z-score in [0, 10]")
        _non_negative(f"{prefix}.sum.h_vel_z_distance_nmi", d.sum.h_vel_z_distance_nmi)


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
    return Alerter(
        levels=tuple(thresholds_of(lv) for lv in al.levels),
        lookahead=float(d.lookahead_s),
        corrective_level=d.corrective_level,
        sum=sum_scores_of(d.sum),
    )


def sum_scores_of(c: Optional[SUMConf]) -> Optional[SUMScores]:
    """The SI z-scores of a detector's ``sum`` block (None: no SUM)."""
    if c is None:
        return None
    return SUMScores(
        h_pos=float(c.h_pos_z_score),
        h_vel_min=float(c.h_vel_z_score_min),
        h_vel_max=float(c.h_vel_z_score_max),
        h_vel_distance=float(c.h_vel_z_distance_nmi) * u.NMI,
        v_pos=float(c.v_pos_z_score),
        v_vel=float(c.v_vel_z_score),
    )


def plan_of(sc: ScenarioConf) -> FlightPlans:
    """The scenario's routes and clock in SI."""
    n, w = len(sc.aircraft), max(len(a.waypoints) for a in sc.aircraft)
    arr = {k: np.full((n, w), np.nan) for k in ("lat_deg", "lon_deg", "alt", "tas")}
    for i, ac in enumerate(sc.aircraft):
        k = len(ac.waypoints)
        arr["lat_deg"][i, :k] = [p.lat_deg for p in ac.waypoints]
        arr["lon_deg"][i, :k] = [p.lon_deg for p in ac.waypoints]
        arr["alt"][i, :k] = [p.alt_ft * u.FT for p in ac.waypoints]
        arr["tas"][i, :k] = [p.tas_kt * u.KT for p in ac.waypoints]
    owners = [i for i, a in enumerate(sc.aircraft) if a.role == Role.ownship]
    return FlightPlans(
        ids=tuple(a.id for a in sc.aircraft),
        ownship=owners[0] if owners else 0,
        count=np.array([len(a.waypoints) for a in sc.aircraft]),
        box=box_of(sc),
        dt=float(sc.dt_s),
        t_max=float(sc.duration_s if sc.duration_s is not None else sc.max_duration_s),
        open_ended=sc.duration_s is None,
        wind=wind_of(sc.wind),
        **arr,
    )


def wind_of(w: WindConf) -> tuple:
    """(east, north) m/s of a wind blowing from ``from_deg``: it moves toward from_deg + 180."""
    to = np.radians(w.from_deg + 180.0)
    speed = w.speed_kt * u.KT
    return (float(speed * np.sin(to)) + 0.0, float(speed * np.cos(to)) + 0.0) if speed > 0 else (0.0, 0.0)


def detector_of(d: DetectorConf) -> DetectorParams:
    """The detector's parameters in SI."""
    ca = None
    if d.ca is not None:
        ca = CACriterion(
            distance=d.ca.distance_nmi * u.NMI,
            height=d.ca.height_ft * u.FT,
            horizon=float(d.ca.horizon_s),
            sample=float(d.ca.sample_s),
            sampled=d.ca.mode == CAMode.sampled,
        )
    filt = (
        AlertFilter(
            hysteresis=float(d.hysteresis_s),
            persistence=float(d.persistence_s),
            m=int(d.alerting_m),
            n=int(d.alerting_n),
        )
        if d.alerting_hysteresis
        else None
    )
    return DetectorParams(
        name=d.name,
        kind=d.kind.value,
        alerter=alerter_of(d) if d.kind == DetectorKind.dwc else None,
        alerter_index=int(d.alerter_index),
        corrective_level=int(d.corrective_level),
        lowc_score=int(d.lowc_score),
        ca=ca,
        alert_filter=filt,
        neighbours=d.neighbours.method.value,
        thesis_cell=d.neighbours.thesis_cell_nmi * u.NMI,
    )
