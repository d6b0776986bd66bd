"""The unit boundary of the ``air`` kind: its scenario, vehicle and detector groups (documents'
units, :mod:`config.air.schema`) become the SI objects of ``models`` -- the flight plans, the aircraft
performance, the alerter and the detector -- and the envelope check that needs them (the scenario
flown within the vehicle's performance)."""

from __future__ import annotations

from typing import Optional

import numpy as np

from config.air.schema import (
    CAMode,
    DetectorConf,
    DetectorKind,
    LevelConf,
    Role,
    ScenarioConf,
    SUMConf,
    VehicleConf,
    WindConf,
)
from config.checks import expect as _check
from models import units as u
from models.air.flight.aircraft import Performance, from_openap
from models.air.flight.plan import FlightPlans
from models.air.wellclear.detector import AlertFilter, CACriterion, DetectorParams
from models.air.wellclear.dwc import Alerter, WCVThresholds
from models.air.wellclear.uncertainty import SUMScores
from models.geo import Box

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
