"""Schemas of the airspace resolvers: DAIDALUS bands (``solver/daidalus_bands``)
and TCAS II (``solver/tcas2``), the cost and the recovery; their range checks are
:mod:`config.resolvers.checks`, their SI conversion :mod:`config.resolvers.models`."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Any, Dict, List, Optional

from omegaconf import MISSING

REGIONS = ("NEAR", "MID", "FAR")


@dataclass
class StepConf:
    """How far a still-conflicting resolution is pushed per re-simulation (docs/models.md A6)."""

    alt_ft: float = MISSING
    track_deg: float = MISSING
    gs_kt: float = MISSING
    vs_fpm: float = MISSING
    max_steps: int = MISSING


class ManoeuvreStart(Enum):
    """Which alerted step the band resolution is taken from (the thesis does not say)."""

    first_alert = "first_alert"  # the first step with WCS > 0 that has a band resolution
    first_corrective = "first_corrective"  # the first step with WCS >= 2 (corrective) that has one


class Hold(Enum):
    """How long the resolution is held before the return starts (the thesis returns at the CPA and
    5 s / 10 s before it, and does not say how the return time is chosen)."""

    until_return = "until_return"  # the return-time search around the nominal CPA: earlier while conflict-free
    until_clear = "until_clear"  # never before the CPA: the first conflict-free return at or after it


@dataclass
class ManoeuvreConf:
    """When the bands resolution is flown and how far beyond the band edge (docs/models.md A6; unpublished in the
    thesis, so named here: ``experiment=thesis_interpretation`` sweeps them)."""

    start: ManoeuvreStart = MISSING
    """(shipped value, conf/solver/daidalus_bands.yaml) first_alert | first_corrective: the alerted step the band resolution is taken from"""
    pilot_delay_s: float = MISSING
    """the manoeuvre starts this long after the step it is taken from"""
    edge_margin_steps: float = MISSING
    """the first value flown: band edge + this many ``step`` increments"""


@dataclass
class BandsParamsConf:
    """DAIDALUS band parameters (group ``bands``; composed into ``solver=daidalus_bands`` too)."""

    kinematic: bool = MISSING
    lookahead_s: float = MISSING
    left_hdir_deg: float = MISSING
    right_hdir_deg: float = MISSING
    min_hs_kt: float = MISSING
    max_hs_kt: float = MISSING
    min_vs_fpm: float = MISSING
    max_vs_fpm: float = MISSING
    min_alt_ft: float = MISSING
    max_alt_ft: float = MISSING
    step_hdir_deg: float = MISSING
    step_hs_kt: float = MISSING
    step_vs_fpm: float = MISSING
    step_alt_ft: float = MISSING
    turn_rate_deg_s: float = MISSING
    horizontal_accel_mps2: float = MISSING
    vertical_accel_g: float = MISSING
    vertical_rate_fpm: float = MISSING
    recovery_hdir: bool = MISSING
    recovery_hs: bool = MISSING
    recovery_vs: bool = MISSING
    recovery_alt: bool = MISSING
    min_horizontal_recovery_nmi: float = MISSING
    min_vertical_recovery_ft: float = MISSING
    ca_bands: bool = MISSING
    ca_factor: float = MISSING
    horizontal_nmac_ft: float = MISSING
    vertical_nmac_ft: float = MISSING
    recovery_stability_time_s: float = MISSING
    corrective_region: str = MISSING
    bands_persistence: bool = MISSING
    """with alert hysteresis: bands persistence + resolution hysteresis"""
    persistence_preferred_hdir_deg: Optional[float] = MISSING
    persistence_preferred_hs_kt: Optional[float] = MISSING
    persistence_preferred_vs_fpm: Optional[float] = MISSING
    persistence_preferred_alt_ft: Optional[float] = MISSING


@dataclass
class BandsConf(BandsParamsConf):
    """``solver=daidalus_bands``: the band parameters plus the resolution stepping."""

    name: str = MISSING
    kind: str = MISSING
    step: StepConf = MISSING
    """(shipped value, conf/solver/daidalus_bands.yaml) how far a still-conflicting resolution is pushed per re-simulation (docs/models.md A6)"""
    manoeuvre: ManoeuvreConf = MISSING
    """(shipped value, conf/solver/daidalus_bands.yaml) unpublished in the thesis (experiment=thesis_interpretation sweeps them)"""


@dataclass
class PluginConf(BandsConf):
    """``solver.kind: plugin``: a resolver of the user's (any object with ``propose`` and
    ``controller``, ``models.air.resolution.resolvers.Resolver``) built by Hydra's ``instantiate`` from
    ``resolver`` (``_target_`` and its arguments), with the band parameters (the value ranges)
    and the resolution stepping of ``solver=daidalus_bands``."""

    resolver: Dict[str, Any] = MISSING


@dataclass
class SLConf:
    sl: int = MISSING
    alt_max_ft: float = MISSING
    tau_ta_s: float = MISSING
    dmod_ta_nmi: float = MISSING
    zthr_ta_ft: float = MISSING
    tau_ra_s: float = MISSING
    dmod_ra_nmi: float = MISSING
    zthr_ra_ft: float = MISSING
    alim_ft: float = MISSING
    hmd_ra_ft: float = MISSING


@dataclass
class RAConf:
    rate_fpm: float = MISSING
    increase_rate_fpm: float = MISSING
    limits_fpm: List[float] = MISSING
    delay_initial_s: float = MISSING
    delay_change_s: float = MISSING
    accel_initial_g: float = MISSING
    accel_change_g: float = MISSING
    descend_inhibit_ft: float = MISSING
    table3_climb_max_fpm: Optional[float] = MISSING
    """thesis Table 3: upper end of the climb / descend RA rate (the thesis tables; an intruder's TCAS: null)"""
    table3_maintain_max_fpm: Optional[float] = MISSING
    """thesis Table 3: upper end of the maintain RA rate (the same)"""
    max_reversals: int = MISSING


@dataclass
class TCASTableConf:
    """TCAS II thresholds and RA logic (group ``tcas``; composed into ``solver=tcas2`` too)."""

    lookahead_s: Optional[float] = MISSING
    """the horizon of the air kind's TCAS advisories (an intruder's TCAS in the safety kind: null, it runs every step)"""
    hmd_filter: bool = MISSING
    levels: List[SLConf] = MISSING
    ra: RAConf = MISSING


@dataclass
class TCASConf(TCASTableConf):
    """``solver=tcas2``: the TCAS II table plus the resolution stepping."""

    name: str = MISSING
    kind: str = MISSING
    step: StepConf = MISSING


@dataclass
class RankConf:
    """F_rank per resolution (thesis ch. 4 after NASA GRACE; altitude and TCAS ranks are ours)."""

    track_right: float = MISSING
    track_left: float = MISSING
    vs_up: float = MISSING
    vs_down: float = MISSING
    gs_down: float = MISSING
    gs_up: float = MISSING
    alt_up: float = MISSING
    alt_down: float = MISSING
    tcas_ra: float = MISSING


@dataclass
class CostConf:
    name: str = MISSING
    w_rank: float = MISSING
    w_ht: float = MISSING
    w_wcs: float = MISSING
    lookahead_s: float = MISSING
    """T_lookahead of F_ht"""
    conflict_wcs: int = MISSING
    """a flight "still conflicts" when its WCS reaches this score after the alert"""
    wcs_from: str = MISSING
    """F_wcs counted from the manoeuvre start ("manoeuvre") or the first alert ("alert")"""
    wcs_until: str = MISSING
    """... to the end of the flight ("end") or to the start of the return ("return")"""
    rank: RankConf = MISSING
    published: Dict[str, Dict[str, float]] = MISSING
    """thesis Tables 5-13 costs"""


@dataclass
class RecoverConf:
    step_s: float = MISSING
    """return-time search step around the CPA"""
    max_steps: int = MISSING
    """bound of the search in each direction"""
    rejoin_ahead_s: float = MISSING
    """rejoin waypoint: the route position this long after the return starts"""
    hold: Hold = MISSING
    """until_return: search around the CPA (earlier while clear); until_clear: not before it"""
