"""Config schema of the ``surveillance`` group (safety kind): the sensor the ownship sees the intruder
with and the tracker that turns its reports into the states the DAA uses.  YAML in the documents'
units (NM, ft, kt, fpm, deg); checks in :mod:`config.surveillance.checks`; :mod:`config.surveillance.models` gives the SI objects of
``models.air.surveillance.sensors`` / ``models.air.surveillance.tracking``.  Every value lives in the YAML files.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Optional

from omegaconf import MISSING

# RTCA DO-260B: the 95 % horizontal position bound (m) of each NACp and the 95 % horizontal / vertical
# velocity bounds (m/s) of each NACv
NACP_EPU_M = {5: 926.0, 6: 555.6, 7: 185.2, 8: 92.6, 9: 30.0, 10: 10.0, 11: 3.0}
NACV_H_MPS = {1: 10.0, 2: 3.0, 3: 1.0, 4: 0.3}
NACV_V_MPS = {1: 15.24, 2: 4.57, 3: 1.52, 4: 0.46}


class SurveillanceKind(Enum):
    perfect = "perfect"  # the true states (no sensor, no tracker)
    adsb = "adsb"
    radar = "radar"
    active = "active"


@dataclass
class TrackerConf:
    accel_sd_h_mps2: float = MISSING
    """white-noise acceleration of the constant-velocity filter"""
    accel_sd_v_mps2: float = MISSING
    """white-noise vertical acceleration of the filter"""
    confirm_reports: int = MISSING
    """reports before the track is declared"""
    coast_s: float = MISSING
    """a declared track's life without reports"""


@dataclass
class SurveillanceConf:
    name: str = MISSING
    """the option's name (a label of the tables)"""
    kind: SurveillanceKind = MISSING
    """perfect (the true states), adsb, radar or active"""
    alerter_index: Optional[int] = MISSING
    """the detector's alerter for this sensor's intruders (null: the detector's)"""
    update_s: Optional[float] = MISSING
    """(shipped value, conf/surveillance/active.yaml) DO-185B: one surveillance update a second"""
    latency_s: Optional[float] = MISSING
    """(shipped value, conf/surveillance/adsb.yaml) assumption: uncompensated latency (report age), within DO-260B / DO-317B budgets"""
    range_nmi: Optional[float] = MISSING
    """coverage / declaration range"""
    field_of_regard_az_deg: Optional[float] = MISSING
    """full width about the ownship's track, [0, 360]"""
    field_of_regard_el_deg: Optional[float] = MISSING
    """full height, [0, 180]"""
    p_detect: Optional[float] = MISSING
    """(shipped value, conf/surveillance/active.yaml) assumption"""
    nacp: Optional[int] = MISSING
    """adsb"""
    nacv: Optional[int] = MISSING
    """adsb"""
    altitude_sd_ft: Optional[float] = MISSING
    """adsb / active: the reported altitude"""
    range_sd_ft: Optional[float] = MISSING
    """radar / active"""
    azimuth_sd_deg: Optional[float] = MISSING
    """radar / active"""
    elevation_sd_deg: Optional[float] = MISSING
    """radar"""
    range_bias_max_ft: Optional[float] = MISSING
    """radar / active: half-width b of a range bias drawn once per encounter, uniform on [-b, b] (DEGAS's
    b (2u - 1); its reported variance sigma^2 + b^2; null: none)"""
    azimuth_bias_max_deg: Optional[float] = MISSING
    """radar / active: the same for the bearing"""
    elevation_bias_max_deg: Optional[float] = MISSING
    """radar: the same for the elevation"""
    range_offset_ft: Optional[float] = MISSING
    """radar / active: a fixed error added to every range (DEGAS's Mode S active surveillance: 125 ft; null: none)"""
    min_range_ft: Optional[float] = MISSING
    """radar / active: no report closer than this (null: none)"""
    azimuth_sd_nose_deg: Optional[float] = MISSING
    """radar / active: the bearing error's sigma for an intruder within +-nose_half_width_deg of the
    ownship's track (azimuth_sd_deg elsewhere; null: azimuth_sd_deg everywhere)"""
    nose_half_width_deg: Optional[float] = MISSING
    """radar / active, with azimuth_sd_nose_deg: the sector [-w, w) of relative bearings it holds in"""
    azimuth_clip_sigmas: Optional[float] = MISSING
    """radar / active: the bearing error clipped to this many of its sigmas (DEGAS's active
    surveillance: 27 deg of 9, 45 of 15, i.e. 3; null: not clipped)"""
    field_of_regard_el_tilt_deg: Optional[float] = MISSING
    """radar / active: the elevation of the field of regard's centre (negative: below the horizon; null: 0)"""
    altimetry_error: Optional[str] = MISSING
    """adsb / active: icao_annex10, a barometric bias on the reported altitude of each aircraft, drawn
    once per encounter (models.air.surveillance.altimetry; DEGAS's TSAA altitude model); null: exact"""
    error_tau_s: Optional[float] = MISSING
    """correlation time of a first-order Gauss-Markov error: adsb, of the horizontal position and
    velocity errors (DO-365 Appendix Q: 300 s); radar / active, of the range error (DEGAS's active
    surveillance: 1 s); null: white, drawn anew at every report"""
    altitude_quantum_ft: Optional[float] = MISSING
    """adsb / active: the reported altitude rounded to this step (DO-365 Appendix Q: 25 ft, Mode S; null: not rounded)"""
    near_range_nmi: Optional[float] = MISSING
    """adsb: p_detect within this range, p_detect_far beyond it (null: p_detect everywhere)"""
    p_detect_far: Optional[float] = MISSING
    """adsb: the probability of a due report beyond near_range_nmi"""
    tracker: Optional[TrackerConf] = MISSING
    """the constant-velocity Kalman filter over the reports (perfect: null)"""


ALTIMETRY_MODELS = ("icao_annex10",)
_ADSB_ONLY = ("near_range_nmi", "p_detect_far")  # null for the other kinds
_RANGING_ONLY = (  # radar and active; null otherwise
    "range_bias_max_ft",
    "azimuth_bias_max_deg",
    "range_offset_ft",
    "min_range_ft",
    "azimuth_sd_nose_deg",
    "nose_half_width_deg",
    "azimuth_clip_sigmas",
    "field_of_regard_el_tilt_deg",
)
_REPORTED_ALTITUDE = ("altitude_quantum_ft", "altimetry_error")  # adsb and active; null for radar
_NEEDS = {
    SurveillanceKind.adsb: ("nacp", "nacv", "altitude_sd_ft"),
    SurveillanceKind.radar: ("range_sd_ft", "azimuth_sd_deg", "elevation_sd_deg"),
    SurveillanceKind.active: ("range_sd_ft", "azimuth_sd_deg", "altitude_sd_ft"),
}
