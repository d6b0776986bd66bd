"""Config schema of the ``air`` scenario kind (docs/models.md A): scenario, vehicle and detector groups
(their range checks: :mod:`config.air.checks`); :mod:`config.air.models` is the one place where their document units become
the SI objects of ``models``.

YAML files speak the documents' units; every field name carries its unit.  Every value lives in
the group YAML files; the dataclasses hold types only (``MISSING``).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import List, Optional

from omegaconf import MISSING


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
    """latitude (deg, WGS-84)"""
    lon_deg: float = MISSING
    """longitude (deg, WGS-84)"""
    alt_ft: float = MISSING
    """altitude (ft)"""
    track_deg: float = MISSING
    """track at the waypoint (deg from true north)"""
    tas_kt: float = MISSING
    """true airspeed at the waypoint (kt)"""


@dataclass
class AircraftConf:
    id: str = MISSING
    """the aircraft's name in tables and figures"""
    role: Role = MISSING
    """ownship (flies the resolutions) or intruder"""
    waypoints: List[WaypointConf] = MISSING
    """the planned route, in flight order"""


@dataclass
class BoxConf:
    lat_min_deg: float = MISSING
    """south edge of the area the local projection covers (deg)"""
    lat_max_deg: float = MISSING
    """north edge (deg)"""
    lon_min_deg: float = MISSING
    """west edge (deg)"""
    lon_max_deg: float = MISSING
    """east edge (deg)"""


@dataclass
class WindConf:
    """A constant wind over the whole scenario (the same for every aircraft)."""

    speed_kt: float = MISSING
    """wind speed (kt; 0: still air)"""
    from_deg: float = MISSING
    """where it blows from, clockwise from true north (meteorological)"""


@dataclass
class TablesConf:
    """Which document tables a scenario reproduces (names and titles of its table files)."""

    doc: str = MISSING
    """thesis"""
    label: str = MISSING
    """the document's name of the case, e.g. case1"""
    waypoints: int = MISSING
    """table number of the waypoint table"""
    costs: int = MISSING
    """table number of the resolution cost table (solver=daidalus_bands)"""


@dataclass
class ScenarioConf:
    name: str = MISSING
    """the scenario's name (run folders, tables and figure titles carry it)"""
    kind: ScenarioKind = MISSING
    """the scenario kind (air)"""
    title: str = MISSING
    """the scenario's title on figures"""
    tables: Optional[TablesConf] = MISSING
    """None: tables named by the scenario's own name"""
    dt_s: float = MISSING
    """the fast-time simulation's step (s)"""
    duration_s: Optional[float] = MISSING
    """None: until every aircraft has finished"""
    max_duration_s: float = MISSING
    """a flight that has not finished by then is an error (s)"""
    projection: BoxConf = MISSING
    """the area of the local tangent-plane projection"""
    wind: WindConf = MISSING
    """speed 0: still air (ground track = heading, ground speed = TAS)"""
    aircraft: List[AircraftConf] = MISSING
    """the flights: one ownship and its intruders"""


@dataclass
class VehicleConf:
    name: str = MISSING
    """the option's name"""
    openap_type: str = MISSING
    """OpenAP aircraft type code (e.g. b788): the performance limits not given here"""
    max_bank_deg: float = MISSING
    """(shipped value, conf/vehicle/b788.yaml) airliner bank limit (not in OpenAP)"""
    max_accel_mps2: float = MISSING
    """(shipped value, conf/vehicle/b788.yaml) longitudinal acceleration limit (not in OpenAP)"""
    v_min_kt: Optional[float] = MISSING
    """None: from OpenAP"""
    v_max_kt: Optional[float] = MISSING
    """(shipped value, conf/vehicle/b788.yaml) TAS; OpenAP: min(VMO, MMO) converted at altitude"""
    max_climb_fpm: Optional[float] = MISSING
    """(shipped value, conf/vehicle/b788.yaml) OpenAP WRAP climb_vs_concas maximum"""
    max_descent_fpm: Optional[float] = MISSING
    """(shipped value, conf/vehicle/b788.yaml) OpenAP WRAP descent_vs_concas minimum (magnitude)"""
    ceiling_ft: Optional[float] = MISSING
    """(shipped value, conf/vehicle/b788.yaml) OpenAP ceiling"""


@dataclass
class LevelConf:
    name: str = MISSING
    """Preventive / Corrective / Warning"""
    score: int = MISSING
    """thesis WCS"""
    severity: str = MISSING
    """Caution / Warning"""
    region: str = MISSING
    """DAIDALUS band region NONE / MID / NEAR"""
    dthr_nmi: float = MISSING
    """DWC horizontal distance threshold DTHR (nmi)"""
    zthr_ft: float = MISSING
    """DWC vertical threshold ZTHR (ft)"""
    tthr_s: float = MISSING
    """DWC modified-tau threshold TTHR (s)"""
    tcoa_s: float = MISSING
    """DWC time-to-co-altitude threshold TCOA (s)"""
    alerting_time_s: float = MISSING
    """the level alerts when its volume is entered within this time (s)"""
    early_alerting_time_s: float = MISSING
    """with alert hysteresis: the bands' horizon for an intruder whose alert at this level was raised before the current step (s; DAIDALUS early_alerting_time)"""
    table1_late_s: Optional[float] = MISSING
    """thesis Table 1 values, for the table only"""
    table1_early_s: Optional[float] = MISSING
    """thesis Table 1 values, for the table only"""


@dataclass
class AlerterConf:
    name: str = MISSING
    """the alerter's name (DAIDALUS' alerter id, e.g. DWC_Phase_I)"""
    levels: List[LevelConf] = MISSING
    """its alert levels, least severe first"""


@dataclass
class NeighbourConf:
    method: NeighbourMethod = MISSING
    """(shipped value, conf/detector/do365.yaml) reach (exact grid) | thesis (5 nmi cells, adjacent only) | brute"""
    thesis_cell_nmi: float = MISSING
    """cell size of the thesis' grid (nmi; method thesis)"""


@dataclass
class CAConf:
    mode: CAMode = MISSING
    """continuous (exact CPA) or sampled (the thesis' HiTL samples)"""
    distance_nmi: float = MISSING
    """the conflict cylinder's radius R (nmi)"""
    height_ft: float = MISSING
    """the cylinder's half-height H (ft)"""
    horizon_s: float = MISSING
    """the prediction horizon (s)"""
    sample_s: float = MISSING
    """sample interval of mode sampled (s)"""


@dataclass
class SUMConf:
    """DAIDALUS WCV_TAUMOD_SUM z-scores (its configuration keys without the units suffix)."""

    h_pos_z_score: float = MISSING
    """z-score of the horizontal position uncertainty"""
    h_vel_z_score_min: float = MISSING
    """z-score of the horizontal velocity uncertainty at ranges of h_vel_z_distance and beyond"""
    h_vel_z_score_max: float = MISSING
    """z-score of the horizontal velocity uncertainty towards zero range (it rises from the minimum below h_vel_z_distance)"""
    h_vel_z_distance_nmi: float = MISSING
    """below this horizontal range the velocity z-score rises towards its maximum (nmi)"""
    v_pos_z_score: float = MISSING
    """z-score of the vertical position uncertainty"""
    v_vel_z_score: float = MISSING
    """z-score of the vertical speed uncertainty"""


@dataclass
class DetectorConf:
    name: str = MISSING
    """the option's name"""
    kind: DetectorKind = MISSING
    """dwc (DO-365 DAA Well Clear) or ca (the thesis' conflict alert)"""
    lookahead_s: float = MISSING
    """the alerting logic's lookahead (s)"""
    alerter_index: Optional[int] = MISSING
    """1-based index into alerters used by the pipeline (the safety kind: null, its sensor names the alerter)"""
    corrective_level: int = MISSING
    """(shipped value, conf/detector/do365.yaml) its volume, violated now, is the thesis' LoWC"""
    lowc_score: Optional[int] = MISSING
    """the WCS a pair row counts as a loss of well clear (air and traffic kinds; the safety kind: null)"""
    alerting_hysteresis: bool = MISSING
    """M-of-N + persistence on each pair's level series (DAIDALUS conf)"""
    hysteresis_s: Optional[float] = MISSING
    """air and traffic kinds (the safety kind: null, its alert filter is solver.alert_filter)"""
    persistence_s: Optional[float] = MISSING
    """air and traffic kinds (the safety kind: null)"""
    alerting_m: Optional[int] = MISSING
    """air and traffic kinds (the safety kind: null)"""
    alerting_n: Optional[int] = MISSING
    """air and traffic kinds (the safety kind: null)"""
    alerters: List[AlerterConf] = MISSING
    """the alerters, by 1-based index (DO-365: DWC_Phase_I, then the others of the option)"""
    ca: Optional[CAConf] = MISSING
    """detector=ca"""
    neighbours: Optional[NeighbourConf] = MISSING
    """the pair search of the air and traffic kinds (the safety kind: null, its pairs are given)"""
    sum: Optional[SUMConf] = MISSING
    """sensor uncertainty mitigation: every level's detector is WCV_TAUMOD_SUM"""


# --------------------------------------------------------------------------
# range and cross-field checks
