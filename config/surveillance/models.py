"""The ``surveillance`` group turned into the SI objects of ``models.air.surveillance``: the sensor
(:func:`sensor_of`) and the tracker (:func:`tracker_of`)."""

from __future__ import annotations

import math

from config.surveillance.schema import NACP_EPU_M, NACV_H_MPS, NACV_V_MPS, SurveillanceConf, SurveillanceKind
from models import units as u
from models.air.surveillance import altimetry
from models.air.surveillance.sensors import SIGMA_95, Sensor
from models.air.surveillance.tracking import Tracker


def sensor_of(c: SurveillanceConf):
    """The SI sensor (None: perfect surveillance)."""

    if c.kind == SurveillanceKind.perfect:
        return None
    sd = lambda v, f: 0.0 if v is None else float(v) * f  # noqa: E731
    adsb = c.kind == SurveillanceKind.adsb
    return Sensor(
        kind=c.kind.value,
        update=float(c.update_s),
        latency=0.0 if c.latency_s is None else float(c.latency_s),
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
        tau=0.0 if c.error_tau_s is None else float(c.error_tau_s),
        bias_range=sd(c.range_bias_max_ft, u.FT),
        bias_az=sd(c.azimuth_bias_max_deg, u.DEG),
        bias_el=sd(c.elevation_bias_max_deg, u.DEG),
        min_range=sd(c.min_range_ft, u.FT),
        range_offset=sd(c.range_offset_ft, u.FT),
        sigma_az_nose=-1.0 if c.azimuth_sd_nose_deg is None else float(c.azimuth_sd_nose_deg) * u.DEG,
        nose_half=sd(c.nose_half_width_deg, u.DEG),
        az_clip=0.0 if c.azimuth_clip_sigmas is None else float(c.azimuth_clip_sigmas),
        el_tilt=sd(c.field_of_regard_el_tilt_deg, u.DEG),
        altimetry=None if c.altimetry_error is None else altimetry.icao_annex10(),
        alt_quantum=sd(c.altitude_quantum_ft, u.FT),
        near_range=math.inf if c.near_range_nmi is None else float(c.near_range_nmi) * u.NMI,
        p_detect_far=float(c.p_detect) if c.p_detect_far is None else float(c.p_detect_far),
    )


def tracker_of(c: SurveillanceConf):

    if c.kind == SurveillanceKind.perfect:
        return None
    t = c.tracker
    return Tracker(float(t.accel_sd_h_mps2), float(t.accel_sd_v_mps2), int(t.confirm_reports), float(t.coast_s))
