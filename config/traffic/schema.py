"""Config schema of the ``traffic`` scenario kind: traffic-scale fast-time simulation with DAA for
every aircraft (``models.air.traffic.sim``).  Speeds in kt, altitudes in ft, densities in nmi^2
per aircraft (BlueSky's "busy" = 100, "dense" = 20).  Checks: :mod:`config.traffic.checks`; the
conversion: :mod:`config.traffic.models`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

from omegaconf import MISSING

from config.resolvers.schema import BandsParamsConf

POLICIES = ("preferred_track",)


@dataclass
class TrafficScenarioConf:
    name: str = MISSING
    """the scenario's name (run folders, labels)"""
    kind: str = MISSING
    """traffic"""
    title: str = MISSING
    """the figures' title"""
    flights: Optional[str] = MISSING
    """flight-plan CSV (formats.flights); null: the generator below"""
    duration_s: float = MISSING
    """simulated time"""
    dt_s: float = MISSING
    """the dynamics' step"""
    detect_every_s: float = MISSING
    """DWC over every pair this often"""
    seed: int = MISSING
    """the generator's random stream"""
    # the generator (all null with a flights file)
    n_aircraft: Optional[int] = MISSING
    """aircraft generated (with no flights file)"""
    density_nmi2: Optional[float] = MISSING
    """square area per aircraft"""
    climbing_share: Optional[float] = MISSING
    """share of aircraft climbing or descending at the start"""
    gs_min_kt: Optional[float] = MISSING
    """slowest ground speed drawn"""
    gs_max_kt: Optional[float] = MISSING
    """fastest ground speed drawn"""
    fl_min: Optional[float] = MISSING
    """flight levels (100 ft)"""
    fl_max: Optional[float] = MISSING
    """the highest flight level drawn"""
    vs_min_fpm: Optional[float] = MISSING
    """magnitude of a climb / descent"""
    vs_max_fpm: Optional[float] = MISSING
    """the largest climb / descent rate drawn"""
    nmac_horizontal_ft: float = MISSING
    """the NMAC cylinder's radius"""
    nmac_vertical_ft: float = MISSING
    """the NMAC cylinder's half height"""
    record_pairs: bool = MISSING
    """stream every alerted pair of every detection step to results/alerted_pairs.parquet"""


@dataclass
class TrafficMixConf:
    """The traffic's aircraft (group ``vehicle`` of the traffic kind): OpenAP types, one drawn per flight."""

    name: str = MISSING
    """the mix's name (a label)"""
    types: List[str] = MISSING
    """speeds are clipped into each type's envelope"""
    max_bank_deg: float = MISSING
    """flight-plan traffic: the turn limit of every flight"""
    max_accel_mps2: float = MISSING
    """speed change per second at most"""


@dataclass
class TrafficBandsConf:
    """``solver=traffic_bands``: the resolution every alerted aircraft of a traffic run takes."""

    name: str = MISSING
    """the resolver's name (a label)"""
    kind: str = MISSING
    """traffic_bands"""
    traffic_policy: str = MISSING
    """one of POLICIES"""
    clear_s: float = MISSING
    """(shipped value, conf/solver/traffic_bands.yaml) below the corrective level this long: return to the route"""
    rejoin_ahead_s: float = MISSING
    """(shipped value, conf/solver/traffic_bands.yaml) the return aims at the route position this far ahead"""
    rejoined_nmi: float = MISSING
    """(shipped value, conf/solver/traffic_bands.yaml) back on the route within this cross-track distance"""
    margin_deg: float = MISSING
    """flown beyond the band edge, on the preferred side"""
    bands: BandsParamsConf = MISSING
    """the DAIDALUS bands each alerted aircraft flies (bands/do365a)"""
