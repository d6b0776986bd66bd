"""Config schema of the ``safety`` scenario kind: DAA safety evaluation over encounters sampled from a
statistical encounter model (``models.air.safety``); its checks are :mod:`config.safety.checks`.

Units as in the YAML names (ft, kt, ft/min, deg, s); :mod:`config.safety.models` converts them to the SI parameter objects of the models.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

from omegaconf import MISSING

from config.resolvers.schema import BandsParamsConf, TCASTableConf

DIMENSIONS = ("hdir", "vs")  # the band dimension the pilot flies (track, vertical speed)
OPERATOR_DIMENSIONS = ("hdir", "vs", "alt")  # the operator's: track, vertical speed or R6's altitude targets


PROPOSALS = ("importance", "nominal")
EQUIPAGE = ("none", "tcas2")
CONDITIONING = ("current", "first")


@dataclass
class ProposalConf:
    """One miss distance's bins (edges from -max to max) and the desired proportion of encounters per
    bin (the pairing tool's ``bin_edges_*`` and ``desired_proportions_*``): for the HMD the proposal
    puts these masses on the bins (nominal: uniform on [-max, max]); for the VMD a pair is kept with
    its bin's proportion over the largest (nominal: what the two altitudes give, inside [-max, max])."""

    max_ft: float = MISSING
    """largest miss distance drawn (ft)"""
    edges_ft: List[float] = MISSING
    """bin edges of the proposal (ft), symmetric about 0"""
    proportions: List[float] = MISSING
    """the proposal's relative density per bin (weighted back to the nominal uniform one)"""


@dataclass
class PairingConf:
    proposal: str = MISSING
    """importance (weighted) or nominal (the nominal encounters themselves, unit weights)"""
    tca_s: int = MISSING
    """s from the start of the tracks to the time of closest approach"""
    hmd: ProposalConf = MISSING
    """(shipped value, conf/scenario/safety_uncor.yaml) UncorVsUncor.ini bin_edges_HMD (18240 ft: 3 NM) and desired_proportions_HMD"""
    vmd: ProposalConf = MISSING
    """(shipped value, conf/scenario/safety_uncor.yaml) UncorVsUncor.ini bin_edges_VMD and desired_proportions_VMD"""
    min_start_vertical_ft: float = MISSING
    """a pair closer than both of these at the start is not kept"""
    min_start_horizontal_nmi: float = MISSING
    """(shipped value, conf/scenario/safety_uncor.yaml) UncorVsUncor.ini R_min"""
    reject_placement_miss: bool = MISSING
    """the pairing tool's check: a placed pair whose actual HMD / VMD (over the whole tracks) misses the
    drawn one by 500 ft / 20 ft or more is not kept (false: every placed pair is, the nominal model's set)"""
    chunk: int = MISSING
    """candidate pairs drawn at a time"""
    max_candidates_per_encounter: int = MISSING
    """candidates per encounter at most, else an error"""


@dataclass
class TrackLimitsConf:
    """Dynamics every sampled intruder track is flown with; the ownship's are these with its performance
    (:class:`OwnshipConf`) on top."""

    max_bank_deg: float = MISSING
    """the tracks' bank limit (their turn rate at their speed)"""
    max_accel_kt_s: float = MISSING
    """airspeed change per second at most"""
    max_climb_fpm: float = MISSING
    """vertical rate limit upwards"""
    max_descent_fpm: float = MISSING
    """vertical rate limit downwards"""
    min_speed_kt: float = MISSING
    """slowest airspeed of a track"""
    max_speed_kt: float = MISSING
    """fastest airspeed of a track"""


@dataclass
class OwnshipConf:
    """The ownship's performance: its sampled track and every mitigated manoeuvre are flown within it.
    A null takes the value the DAA's bands assume (``solver.bands``) or, for the climb and descent
    rates, the intruders' ``track_limits``: bands and flight read the same values unless set apart."""

    name: str = MISSING
    """the name the metrics rows carry (scenario/ownship=<name>)"""
    model: Optional[str] = MISSING
    """the encounter model its track is drawn from: a shipped model's name (encounter_models.MODELS,
    e.g. male_uncor) or a parameter file's path (null: the intruders' scenario.intruder_model, a manned track)"""
    altitude_layers_ft: Optional[List[float]] = MISSING
    """AGL edges of its model's layers (null: the shipped model's own; a path's model needs them);
    only with a model of its own"""
    trajectories: Optional[str] = MISSING
    """its tracks cut from recorded trajectories instead of a model: a folder in em-pairing's format
    (metadata.csv and one CSV per trajectory) or a shipped set's name (em_pairing_example)"""
    sample_by_duration: bool = MISSING
    """trajectories drawn in proportion to their length (sampleByDurationOwnship); false: uniformly"""
    turn_rate_deg_s: Optional[float] = MISSING
    """the turn rate it turns at, at most (null: solver.bands.turn_rate_deg_s); the bank limit of
    track_limits applies too"""
    vertical_accel_g: Optional[float] = MISSING
    """the vertical acceleration a vertical-speed change is flown at (null: solver.bands.vertical_accel_g)"""
    horizontal_accel_mps2: Optional[float] = MISSING
    """the acceleration of a speed change (null: solver.bands.horizontal_accel_mps2)"""
    max_climb_fpm: Optional[float] = MISSING
    """its climb limit, also R6's maximum vertical rate (null: track_limits.max_climb_fpm)"""
    max_descent_fpm: Optional[float] = MISSING
    """its descent limit (null: track_limits.max_descent_fpm)"""
    max_bank_deg: Optional[float] = MISSING
    """its bank limit (null: track_limits.max_bank_deg)"""
    min_speed_kt: Optional[float] = MISSING
    """its slowest airspeed (null: track_limits.min_speed_kt)"""
    max_speed_kt: Optional[float] = MISSING
    """its fastest airspeed (null: track_limits.max_speed_kt)"""


@dataclass
class OwnProfileConf:
    """A named ownship profile (e.g. a UAS) flown straight at constant airspeed and vertical rate,
    instead of a track sampled from the model."""

    name: str = MISSING
    """the profile's name (a label)"""
    speed_kt: float = MISSING
    """constant airspeed"""
    vs_fpm: float = MISSING
    """constant vertical rate"""
    alt_ft: float = MISSING
    """AGL at the start"""


@dataclass
class IntruderEquipageConf:
    """``scenario/intruder_equipage``: ``none`` (on its track) or ``tcas2`` (it carries TCAS II and its
    pilot flies the RAs)."""

    name: str = MISSING
    """none or tcas2"""
    tcas: Optional[TCASTableConf] = MISSING
    """tcas2 only"""


@dataclass
class AltimetryConf:
    """``scenario/altimetry``: each encounter's P(NMAC) under barometric altimetry error besides its
    NMAC (models.air.surveillance.altimetry, DEGAS's CommonMetrics.compute_pNMAC), a column per flight
    and a row of the study."""

    name: str = MISSING
    """the error table: icao_annex10 (ICAO Annex 10 Vol. IV 4.4.2.4)"""
    own_transponder: str = MISSING
    """mode_s (a good altimeter: lambda_1), mode_c or none (the table's mixture)"""
    intruder_transponder: str = MISSING
    """the same for the intruder"""


@dataclass
class SafetyScenarioConf:
    name: str = MISSING
    """the scenario's name (run folders, labels)"""
    kind: str = MISSING
    """safety"""
    title: str = MISSING
    """the figures' title"""
    intruder_model: str = MISSING
    """the intruders' encounter model: a shipped model's name (encounter_models.MODELS) or a parameter file's path"""
    dirichlet_alpha: float = MISSING
    """prior count added to every bin count (0: the counts as they are)"""
    conditioning: str = MISSING
    """current: transitions given the current rates (the definition); first: MIT's fast path"""
    geographic_domain: Optional[int] = MISSING
    """1-based G held for every aircraft drawn from a manned model (null: sampled); MIT holds none of a
    UAS model built from statistics"""
    airspace_class: Optional[int] = MISSING
    """1-based A held as geographic_domain is (null: sampled)"""
    altitude_layers_ft: Optional[List[float]] = MISSING
    """AGL edges of the intruder model's layers L, initial altitude uniform inside (null: the shipped
    model's own; a path's model needs them)"""
    n_encounters: int = MISSING
    """per batch (one job)"""
    n_batches: int = MISSING
    """experiment=safety_uncor sweeps scenario.batch over range(n_batches)"""
    batch: int = MISSING
    """this job's batch index (a sweep sets it)"""
    seed: int = MISSING
    """with the batch index: the batch's random stream"""
    duration_s: int = MISSING
    """length of every track (1 s steps)"""
    ownship: OwnshipConf = MISSING
    """the ownship's model and performance (scenario/ownship)"""
    own_profile: Optional[OwnProfileConf] = MISSING
    """null: the ownship's track is sampled from the model too"""
    intruder_equipage: IntruderEquipageConf = MISSING
    """none: unequipped, on its track; tcas2"""
    pairing: PairingConf = MISSING
    """how the two tracks are placed and weighted (models.air.safety.pairing)"""
    track_limits: TrackLimitsConf = MISSING
    """(shipped value, conf/scenario/safety_uncor.yaml) the project's point-mass dynamics (assumption: MIT's run_dynamics_fast is not used)"""
    nmac_horizontal_ft: float = MISSING
    """the NMAC cylinder's radius"""
    nmac_vertical_ft: float = MISSING
    """the NMAC cylinder's half height"""
    altimetry: Optional[AltimetryConf] = MISSING
    """null: the NMAC on the true altitudes only; scenario/altimetry=icao_annex10 adds P(NMAC) under altimetry error"""
    n_bootstrap: int = MISSING
    """resamples of the ratios' 95 % percentile-bootstrap intervals"""


@dataclass
class PilotConf:
    """``solver=pilot_bands``: the ownship's pilot flying the DAIDALUS bands (models.air.safety.flights)."""

    name: str = MISSING
    """the pilot's name (a label of the tables)"""
    kind: str = MISSING
    """pilot_bands"""
    delay_s: float = MISSING
    """from the first alert at `level` to the start of the manoeuvre"""
    level: int = MISSING
    """alert level that calls for the manoeuvre (2: corrective)"""
    clear_s: float = MISSING
    """below `level` this long: back to the track"""
    dimension: str = MISSING
    """band dimension flown: hdir (track) or vs (vertical speed), preferred side"""
    margin_deg: float = MISSING
    """flown beyond a track band's edge, on the preferred side"""
    vs_margin_fpm: float = MISSING
    """flown beyond a vertical-speed band's edge"""
    bands: BandsParamsConf = MISSING
    """the DAIDALUS bands the pilot reads (bands/do365a; no persistence in the safety kind)"""


@dataclass
class AlertFilterConf:
    """DEGAS's processing of the alert before the pilot (models.air.safety.alert_filter): an M-of-N
    filter, then a hysteresis filter, at 1 Hz."""

    samples: int = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) MofNFilter numSamples: the window"""
    upgrade: int = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) numSamplesUp: samples at a higher level that raise it"""
    downgrade: int = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) numSamplesDown: samples at a lower level that lower it"""
    hold_s: int = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) HysteresisFilter signalHoldTime: a level held this long before it may fall"""


@dataclass
class AltitudeManoeuvreConf:
    """R6's vertical manoeuvre (the operator's ``alt`` dimension): an altitude target from the altitude
    bands beyond the minimum suggestion, flown at a vertical rate (models.air.safety.pilot)."""

    k: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) altitudeK: gamma shape of the change beyond the minimum"""
    theta_ft: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) altitudeTheta"""
    offset_ft: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) altitudeOffset"""
    bin_ft: float = MISSING
    """the altitude bins targets are rounded to (R6 release 5.0: 100 ft; 0: not rounded)"""
    floor_ft: float = MISSING
    """no target below this AGL (R6 release 6.0: 500 ft)"""
    rate_fpm: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) desiredVertRate_ftpm: the rate a target is flown at"""


@dataclass
class OperatorConf:
    """``solver=pilot_degas``: DEGAS's stochastic operator model flying the DAIDALUS bands
    (models.air.safety.pilot; values of HeuristicOperatorModelR6)."""

    name: str = MISSING
    """the pilot's name (a label of the tables)"""
    kind: str = MISSING
    """pilot_degas"""
    level: int = MISSING
    """alert level that calls for a response (2: corrective)"""
    coordination_below_level: int = MISSING
    """alerts below it are coordinated with ATC (3: warnings act at once)"""
    initial_delay_min_s: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) initialDelayMin"""
    initial_delay_mean_s: float = MISSING
    """exponential part"""
    coordination_delay_min_s: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) coordDelayMin"""
    coordination_delay_k: float = MISSING
    """gamma shape"""
    coordination_delay_theta_s: float = MISSING
    """gamma scale"""
    execution_delay_min_s: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) executionDelayMin"""
    execution_delay_mean_s: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) executionDelayMu (exponential)"""
    update_min_s: List[float] = MISSING
    """none, proximate, preventive, corrective, warning, violation"""
    update_mean_s: List[float] = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) meanUpdateTimes (exponential)"""
    p_follow_min: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) probFollowMinDev"""
    max_relative_turn_deg: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) maxRelativeHdg"""
    prob_turn: List[List[float]] = MISSING
    """rows by the ownship's maximum vertical rate (0, <= 1000 ft/min, above), columns by its maximum
    turn rate (0, <= 2 deg/s, above), as uas_pilot_model_r6.slx's lookups index it"""
    by_alert_level: bool = MISSING
    """R6's choice weighing each option's alert level (false: the conflict-free band edges only)"""
    prob_left_turn: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) probLeftTurn: a left turn when nothing tells the sides apart"""
    prob_descend: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) probDescend: a descent when nothing tells the vertical options apart"""
    turn_k: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) turnK: turn beyond the minimum, Gamma(k, theta) + offset"""
    turn_theta_deg: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) turnTheta"""
    turn_offset_deg: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) turnOffset"""
    turn_k_alt: float = MISSING
    """gamma shape of a turn that does not follow the minimum deviation (R6 as constructed: turnK's 6.21)"""
    turn_theta_alt_deg: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) turnTheta_alt"""
    turn_offset_alt_deg: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) turnOffset_alt"""
    vs_margin_fpm: Optional[float] = MISSING
    """with the vs dimension only: flown beyond a vertical-speed band's edge (null otherwise)"""
    dimensions: List[str] = MISSING
    """hdir (turns) and one vertical: alt (R6's altitude targets) or vs (a vertical-speed band edge)"""
    altitude: Optional[AltitudeManoeuvreConf] = MISSING
    """R6's altitude manoeuvre, with the alt dimension only (null otherwise)"""
    heading_bin_deg: float = MISSING
    """turn targets rounded to this heading bin (R6 release 5.0: 5 deg; 0: not rounded)"""
    clear_s: float = MISSING
    """(shipped value, conf/solver/pilot_degas.yaml) alertHoldTime: below the trigger this long, and the return itself clear, then back"""
    alert_filter: Optional[AlertFilterConf] = MISSING
    """DEGAS's M-of-N and hysteresis filters on the alert the pilot sees (null: the raw alert)"""
    responds: bool = MISSING
    """false: the ownship has no DAA (solver=unequipped), the intruder's TCAS II alone"""
    bands: BandsParamsConf = MISSING
    """the DAIDALUS bands R6 reads (bands/do365a; no persistence in the safety kind)"""
