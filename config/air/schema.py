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
    kind: ScenarioKind = MISSING
    title: str = MISSING
    tables: Optional[TablesConf] = MISSING
    """None: tables named by the scenario's own name"""
    dt_s: float = MISSING
    duration_s: Optional[float] = MISSING
    """None: until every aircraft has finished"""
    max_duration_s: float = MISSING
    projection: BoxConf = MISSING
    wind: WindConf = MISSING
    """speed 0: still air (ground track = heading, ground speed = TAS)"""
    aircraft: List[AircraftConf] = MISSING


@dataclass
class VehicleConf:
    name: str = MISSING
    openap_type: str = MISSING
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
    zthr_ft: float = MISSING
    tthr_s: float = MISSING
    tcoa_s: float = MISSING
    alerting_time_s: float = MISSING
    early_alerting_time_s: float = MISSING
    table1_late_s: Optional[float] = MISSING
    """thesis Table 1 values, for the table only"""
    table1_early_s: Optional[float] = MISSING


@dataclass
class AlerterConf:
    name: str = MISSING
    levels: List[LevelConf] = MISSING


@dataclass
class NeighbourConf:
    method: NeighbourMethod = MISSING
    """(shipped value, conf/detector/do365.yaml) reach (exact grid) | thesis (5 nmi cells, adjacent only) | brute"""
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
    ca: Optional[CAConf] = MISSING
    """detector=ca"""
    neighbours: Optional[NeighbourConf] = MISSING
    """the pair search of the air and traffic kinds (the safety kind: null, its pairs are given)"""
    sum: Optional[SUMConf] = MISSING
    """sensor uncertainty mitigation: every level's detector is WCV_TAUMOD_SUM"""


# --------------------------------------------------------------------------
# range and cross-field checks
