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
    """altitude step of a still-conflicting altitude resolution (ft)"""
    track_deg: float = MISSING
    """track step of a still-conflicting track resolution (deg)"""
    gs_kt: float = MISSING
    """ground-speed step of a still-conflicting speed resolution (kt)"""
    vs_fpm: float = MISSING
    """vertical-speed step of a still-conflicting vertical-speed resolution (ft/min)"""
    max_steps: int = MISSING
    """at most this many steps beyond the first value flown; then the resolution is given up as still conflicting"""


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
    """true: kinematic bands (the turn, acceleration and level-out manoeuvres below); false: instantaneous bands"""
    lookahead_s: float = MISSING
    """DAIDALUS lookahead_time: the horizon of every band computation (s)"""
    left_hdir_deg: float = MISSING
    """horizontal-direction bands reach this far left of the current track (deg, 0-180)"""
    right_hdir_deg: float = MISSING
    """... and this far right (deg, 0-180)"""
    min_hs_kt: float = MISSING
    """lowest ground speed of the horizontal-speed bands (kt)"""
    max_hs_kt: float = MISSING
    """highest ground speed of the horizontal-speed bands (kt)"""
    min_vs_fpm: float = MISSING
    """lowest vertical speed of the vertical-speed bands (ft/min, negative: descent)"""
    max_vs_fpm: float = MISSING
    """highest vertical speed of the vertical-speed bands (ft/min)"""
    min_alt_ft: float = MISSING
    """lowest altitude of the altitude bands (ft)"""
    max_alt_ft: float = MISSING
    """highest altitude of the altitude bands (ft)"""
    step_hdir_deg: float = MISSING
    """grid step of the horizontal-direction bands (deg)"""
    step_hs_kt: float = MISSING
    """grid step of the horizontal-speed bands (kt)"""
    step_vs_fpm: float = MISSING
    """grid step of the vertical-speed bands (ft/min)"""
    step_alt_ft: float = MISSING
    """grid step of the altitude bands (ft)"""
    turn_rate_deg_s: float = MISSING
    """turn rate of the kinematic track manoeuvre (deg/s; DAIDALUS turn_rate)"""
    horizontal_accel_mps2: float = MISSING
    """acceleration of the kinematic ground-speed manoeuvre (m/s^2)"""
    vertical_accel_g: float = MISSING
    """vertical acceleration of the kinematic vertical-speed and level-out manoeuvres (g = 9.80665 m/s^2)"""
    vertical_rate_fpm: float = MISSING
    """climb / descent rate of the altitude bands' level-out (ft/min; 0: instantaneous altitude bands)"""
    recovery_hdir: bool = MISSING
    """compute recovery bands for horizontal direction when every direction is red"""
    recovery_hs: bool = MISSING
    """the same for horizontal speed"""
    recovery_vs: bool = MISSING
    """the same for vertical speed"""
    recovery_alt: bool = MISSING
    """the same for altitude"""
    min_horizontal_recovery_nmi: float = MISSING
    """smallest horizontal separation a recovery band must keep (nmi; DAIDALUS min_horizontal_recovery)"""
    min_vertical_recovery_ft: float = MISSING
    """smallest vertical separation a recovery band must keep (ft)"""
    ca_bands: bool = MISSING
    """collision-avoidance bands: recovery shrinks its volume (by ca_factor) down to the NMAC cylinder before it saturates"""
    ca_factor: float = MISSING
    """each collision-avoidance step shrinks the recovery volume by this fraction (0-1; DAIDALUS ca_factor)"""
    horizontal_nmac_ft: float = MISSING
    """radius of the NMAC cylinder the recovery volume may not shrink below (ft)"""
    vertical_nmac_ft: float = MISSING
    """half-height of that cylinder (ft)"""
    recovery_stability_time_s: float = MISSING
    """added to the time to recovery before the recovery bands are computed (s; DAIDALUS recovery_stability_time)"""
    corrective_region: str = MISSING
    """the band region (NEAR, MID or FAR) from which an alert counts as corrective"""
    bands_persistence: bool = MISSING
    """with alert hysteresis: bands persistence + resolution hysteresis"""
    persistence_preferred_hdir_deg: Optional[float] = MISSING
    """with alert hysteresis: the resolution keeps its preferred direction while within this of the raw resolution (deg; null: off)"""
    persistence_preferred_hs_kt: Optional[float] = MISSING
    """the same for horizontal speed (kt)"""
    persistence_preferred_vs_fpm: Optional[float] = MISSING
    """the same for vertical speed (ft/min)"""
    persistence_preferred_alt_ft: Optional[float] = MISSING
    """the same for altitude (ft)"""


@dataclass
class BandsConf(BandsParamsConf):
    """``solver=daidalus_bands``: the band parameters plus the resolution stepping."""

    name: str = MISSING
    """the option's name (results and tables carry it)"""
    kind: str = MISSING
    """the resolver kind that flies it (daidalus_bands, pilot_bands, plugin, ...)"""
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
    """``_target_`` (a dotted path) and its keyword arguments: the user's resolver, built by Hydra's instantiate"""


@dataclass
class SLConf:
    sl: int = MISSING
    """sensitivity level (1-8)"""
    alt_max_ft: float = MISSING
    """the level holds up to and including this ownship altitude (ft; .inf for the top level)"""
    tau_ta_s: float = MISSING
    """TA tau threshold (s)"""
    dmod_ta_nmi: float = MISSING
    """TA modified-range threshold DMOD (nmi)"""
    zthr_ta_ft: float = MISSING
    """TA relative-altitude threshold ZTHR (ft)"""
    tau_ra_s: float = MISSING
    """RA tau threshold (s; 0: no RAs at this level)"""
    dmod_ra_nmi: float = MISSING
    """RA modified-range threshold DMOD (nmi)"""
    zthr_ra_ft: float = MISSING
    """RA relative-altitude threshold ZTHR (ft)"""
    alim_ft: float = MISSING
    """ALIM: the vertical separation at closest approach an RA aims for (ft)"""
    hmd_ra_ft: float = MISSING
    """RA horizontal miss-distance filter threshold (ft; with hmd_filter)"""


@dataclass
class RAConf:
    rate_fpm: float = MISSING
    """vertical rate of an initial climb / descend RA (ft/min)"""
    increase_rate_fpm: float = MISSING
    """vertical rate of a strengthened (increase) RA (ft/min)"""
    limits_fpm: List[float] = MISSING
    """the preventive RAs' vertical-speed limits, weakest first (ft/min; thesis Table 3)"""
    delay_initial_s: float = MISSING
    """pilot response delay to the first RA (s)"""
    delay_change_s: float = MISSING
    """pilot response delay to a strengthening or reversal (s)"""
    accel_initial_g: float = MISSING
    """vertical acceleration flown for the first RA (g)"""
    accel_change_g: float = MISSING
    """vertical acceleration flown for a strengthening or reversal (g)"""
    descend_inhibit_ft: float = MISSING
    """no descend RA below this ownship altitude (ft)"""
    table3_climb_max_fpm: Optional[float] = MISSING
    """thesis Table 3: upper end of the climb / descend RA rate (the thesis tables; an intruder's TCAS: null)"""
    table3_maintain_max_fpm: Optional[float] = MISSING
    """thesis Table 3: upper end of the maintain RA rate (the same)"""
    max_reversals: int = MISSING
    """sense reversals allowed per encounter"""


@dataclass
class TCASTableConf:
    """TCAS II thresholds and RA logic (group ``tcas``; composed into ``solver=tcas2`` too)."""

    lookahead_s: Optional[float] = MISSING
    """the horizon of the air kind's TCAS advisories (an intruder's TCAS in the safety kind: null, it runs every step)"""
    hmd_filter: bool = MISSING
    """apply the horizontal miss-distance filter (an RA is not issued when the projected miss distance exceeds hmd_ra_ft)"""
    levels: List[SLConf] = MISSING
    """the sensitivity levels by ownship altitude, lowest first (thesis Table 2)"""
    ra: RAConf = MISSING
    """RA rates, limits, pilot delays and accelerations"""


@dataclass
class TCASConf(TCASTableConf):
    """``solver=tcas2``: the TCAS II table plus the resolution stepping."""

    name: str = MISSING
    """the option's name"""
    kind: str = MISSING
    """the resolver kind (tcas2)"""
    step: StepConf = MISSING
    """how far a still-conflicting RA is pushed per re-simulation"""


@dataclass
class RankConf:
    """F_rank per resolution (thesis ch. 4 after NASA GRACE; altitude and TCAS ranks are ours)."""

    track_right: float = MISSING
    """F_rank of a right turn"""
    track_left: float = MISSING
    """F_rank of a left turn"""
    vs_up: float = MISSING
    """F_rank of a climb (vertical-speed resolution)"""
    vs_down: float = MISSING
    """F_rank of a descent (vertical-speed resolution)"""
    gs_down: float = MISSING
    """F_rank of a slow-down"""
    gs_up: float = MISSING
    """F_rank of a speed-up"""
    alt_up: float = MISSING
    """F_rank of an altitude resolution upwards"""
    alt_down: float = MISSING
    """F_rank of an altitude resolution downwards"""
    tcas_ra: float = MISSING
    """F_rank of a TCAS II RA"""


@dataclass
class CostConf:
    name: str = MISSING
    """the option's name"""
    w_rank: float = MISSING
    """weight of F_rank, the manoeuvre's preference rank, in the thesis cost"""
    w_ht: float = MISSING
    """weight of F_ht, the time the ownship holds the resolution off its route"""
    w_wcs: float = MISSING
    """weight of F_wcs, the well-clear severity accumulated over the flight"""
    lookahead_s: float = MISSING
    """T_lookahead of F_ht"""
    conflict_wcs: int = MISSING
    """a flight "still conflicts" when its WCS reaches this score after the alert"""
    wcs_from: str = MISSING
    """F_wcs counted from the manoeuvre start ("manoeuvre") or the first alert ("alert")"""
    wcs_until: str = MISSING
    """... to the end of the flight ("end") or to the start of the return ("return")"""
    rank: RankConf = MISSING
    """F_rank of each manoeuvre kind"""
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
