"""Config schema of the ``surveillance`` group (safety kind): the sensor the ownship sees the intruder
with and the tracker that turns its reports into the states the DAA uses.  YAML in the documents'
units (NM, ft, kt, fpm, deg); :func:`sensor_of` / :func:`tracker_of` give the SI objects of
``models.air.surveillance.sensors`` / ``models.air.surveillance.tracking``.  Every value lives in the YAML files.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from typing import Optional

from omegaconf import MISSING

from config.checks import expect as _check
from config.checks import non_negative as _non_negative
from config.checks import positive as _positive
from models import units as u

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
    accel_sd_h_mps2: float = MISSING  # white-noise acceleration of the constant-velocity filter
    accel_sd_v_mps2: float = MISSING
    confirm_reports: int = MISSING  # reports before the track is declared
    coast_s: float = MISSING  # a declared track's life without reports


@dataclass
class SurveillanceConf:
    name: str = MISSING
    kind: SurveillanceKind = MISSING
    alerter_index: Optional[int] = MISSING  # the detector's alerter for this sensor's intruders (null: the detector's)
    update_s: Optional[float] = MISSING
    latency_s: Optional[float] = MISSING
    range_nmi: Optional[float] = MISSING  # coverage / declaration range
    field_of_regard_az_deg: Optional[float] = MISSING  # full width about the ownship's track, [0, 360]
    field_of_regard_el_deg: Optional[float] = MISSING  # full height, [0, 180]
    p_detect: Optional[float] = MISSING
    nacp: Optional[int] = MISSING  # adsb
    nacv: Optional[int] = MISSING  # adsb
    altitude_sd_ft: Optional[float] = MISSING  # adsb / active: the reported altitude
    range_sd_ft: Optional[float] = MISSING  # radar / active
    azimuth_sd_deg: Optional[float] = MISSING  # radar / active
    elevation_sd_deg: Optional[float] = MISSING  # radar
    tracker: Optional[TrackerConf] = MISSING


_NEEDS = {
    SurveillanceKind.adsb: ("nacp", "nacv", "altitude_sd_ft"),
    SurveillanceKind.radar: ("range_sd_ft", "azimuth_sd_deg", "elevation_sd_deg"),
    SurveillanceKind.active: ("range_sd_ft", "azimuth_sd_deg", "altitude_sd_ft"),
}


def validate(c: SurveillanceConf, n_alerters: int, prefix: str = "surveillance") -> None:
    if c.kind == SurveillanceKind.perfect:
        return
    for key in ("update_s", "latency_s", "range_nmi", "field_of_regard_az_deg", "field_of_regard_el_deg", "p_detect"):
        _check(getattr(c, key) is not None, f"{prefix}.{key}", None, f"a value for surveillance kind {c.kind.value}")
    for key in _NEEDS[c.kind]:
        _check(getattr(c, key) is not None, f"{prefix}.{key}", None, f"a value for surveillance kind {c.kind.value}")
    _positive(f"{prefix}.update_s", c.update_s)
    _check(0.0 <= c.latency_s <= 10.0, f"{prefix}.latency_s", c.latency_s, "a latency in [0, 10] s")
    _check(0.0 < c.range_nmi <= 100.0, f"{prefix}.range_nmi", c.range_nmi, "a range in (0, 100] NM")
    _check(
        0.0 <= c.field_of_regard_az_deg <= 360.0,
        f"{prefix}.field_of_regard_az_deg",
        c.field_of_regard_az_deg,
        "a field of regard in [0, 360] deg",
    )
    _check(
        0.0 <= c.field_of_regard_el_deg <= 180.0,
        f"{prefix}.field_of_regard_el_deg",
        c.field_of_regard_el_deg,
        "a field of regard in [0, 180] deg",
    )
    _check(0.0 < c.p_detect <= 1.0, f"{prefix}.p_detect", c.p_detect, "a probability in (0, 1]")
    if c.kind == SurveillanceKind.adsb:
        _check(c.nacp in NACP_EPU_M, f"{prefix}.nacp", c.nacp, f"a NACp category in {sorted(NACP_EPU_M)}")
        _check(c.nacv in NACV_H_MPS, f"{prefix}.nacv", c.nacv, f"a NACv category in {sorted(NACV_H_MPS)}")
    limits = {"altitude_sd_ft": 1000.0, "range_sd_ft": 6076.0, "azimuth_sd_deg": 45.0, "elevation_sd_deg": 45.0}
    for key, top in limits.items():
        val = getattr(c, key)
        if key in _NEEDS[c.kind] and val is not None:
            _check(0.0 <= val <= top, f"{prefix}.{key}", val, f"a standard deviation in [0, {top:g}]")
    t = c.tracker
    _check(t is not None, f"{prefix}.tracker", None, "the tracker's values")
    _non_negative(f"{prefix}.tracker.accel_sd_h_mps2", t.accel_sd_h_mps2)
    _non_negative(f"{prefix}.tracker.accel_sd_v_mps2", t.accel_sd_v_mps2)
    _check(1 <= t.confirm_reports <= 100, f"{prefix}.tracker.confirm_reports", t.confirm_reports, "a count in [1, 100]")
    _positive(f"{prefix}.tracker.coast_s", t.coast_s)
    if c.alerter_index is not None:
        _check(
            1 <= c.alerter_index <= n_alerters,
            f"{prefix}.alerter_index",
            c.alerter_index,
            f"an alerter of the detector (1..{n_alerters}); the non-cooperative alerter 3 needs detector=do365b or do365b_sum",
        )


def sensor_of(c: SurveillanceConf):
    """The SI sensor (None: perfect surveillance)."""
    from models.air.surveillance.sensors import SIGMA_95, Sensor

    if c.kind == SurveillanceKind.perfect:
        return None
    sd = lambda v, f: 0.0 if v is None else float(v) * f  # noqa: E731
    adsb = c.kind == SurveillanceKind.adsb
    return Sensor(
        kind=c.kind.value,
        update=float(c.update_s),
        latency=float(c.latency_s),
        range_max=float(c.range_nmi) * u.NMI,
        az_half=math.radians(c.field_of_regard_az_deg) / 2,
        el_half=math.radians(c.field_of_regard_el_deg) / 2,
        p_detect=float(c.p_detect),
        sigma_pos_h=NACP_EPU_M[c.nacp] / SIGMA_95 if adsb else 0.0,
        sigma_pos_v=sd(c.altitude_sd_ft, u.FT),
        sigma_vel_h=NACV_H_MPS[c.nacv] / SIGMA_95 if adsb else 0.0,
        sigma_vel_v=NACV_V_MPS[c.nacv] / 1.96 if adsb else 0.0,
        sigma_range=sd(c.range_sd_ft, u.FT),
        sigma_az=sd(c.azimuth_sd_deg, u.DEG),
        sigma_el=sd(c.elevation_sd_deg, u.DEG),
    )


def tracker_of(c: SurveillanceConf):
    from models.air.surveillance.tracking import Tracker

    if c.kind == SurveillanceKind.perfect:
        return None
    t = c.tracker
    return Tracker(float(t.accel_sd_h_mps2), float(t.accel_sd_v_mps2), int(t.confirm_reports), float(t.coast_s))
