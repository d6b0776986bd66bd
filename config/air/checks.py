"""Range and consistency checks of the ``air`` kind's scenario, vehicle and detector groups
(:mod:`config.air.schema`); each failure is one line naming the field."""

from __future__ import annotations

import numpy as np

from config.air.schema import DetectorConf, DetectorKind, Role, ScenarioConf, VehicleConf
from config.checks import expect as _check
from config.checks import non_negative as _non_negative
from config.checks import optional_positive as _optional_positive
from config.checks import positive as _positive
from models.air.flight.aircraft import available_types


def validate_scenario(sc: ScenarioConf, prefix="scenario"):
    _positive(f"{prefix}.dt_s", sc.dt_s)
    _optional_positive(f"{prefix}.duration_s", sc.duration_s)
    _positive(f"{prefix}.max_duration_s", sc.max_duration_s)
    b = sc.projection
    _check(
        -90 <= b.lat_min_deg < b.lat_max_deg <= 90,
        f"{prefix}.projection",
        (b.lat_min_deg, b.lat_max_deg),
        "-90 <= lat_min_deg < lat_max_deg <= 90",
    )
    _check(
        -180 <= b.lon_min_deg < b.lon_max_deg <= 180,
        f"{prefix}.projection",
        (b.lon_min_deg, b.lon_max_deg),
        "-180 <= lon_min_deg < lon_max_deg <= 180",
    )
    _check(0 <= sc.wind.speed_kt <= 300, f"{prefix}.wind.speed_kt", sc.wind.speed_kt, "a wind speed in [0, 300] kt")
    _check(0 <= sc.wind.from_deg <= 360, f"{prefix}.wind.from_deg", sc.wind.from_deg, "a direction in [0, 360] deg")
    _check(len(sc.aircraft) >= 2, f"{prefix}.aircraft", len(sc.aircraft), "at least two aircraft")
    ids = [a.id for a in sc.aircraft]
    _check(len(set(ids)) == len(ids), f"{prefix}.aircraft", ids, "unique aircraft ids")
    owners = [a.id for a in sc.aircraft if a.role == Role.ownship]
    _check(len(owners) <= 1, f"{prefix}.aircraft", owners, "at most one aircraft with role ownship")
    for i, ac in enumerate(sc.aircraft):
        p = f"{prefix}.aircraft[{i}]"
        _check(len(ac.waypoints) >= 2, f"{p}.waypoints", len(ac.waypoints), "a route of at least two waypoints")
        for j, wp in enumerate(ac.waypoints):
            q = f"{p}.waypoints[{j}]"
            _check(-90 <= wp.lat_deg <= 90, f"{q}.lat_deg", wp.lat_deg, "a latitude in [-90, 90] deg")
            _check(-180 <= wp.lon_deg <= 180, f"{q}.lon_deg", wp.lon_deg, "a longitude in [-180, 180] deg")
            _check(-2000 <= wp.alt_ft <= 60000, f"{q}.alt_ft", wp.alt_ft, "an altitude in [-2000, 60000] ft")
            _check(0 <= wp.track_deg <= 360, f"{q}.track_deg", wp.track_deg, "a track in [0, 360] deg")
            _positive(f"{q}.tas_kt", wp.tas_kt)
        lat = [w.lat_deg for w in ac.waypoints]
        lon = [w.lon_deg for w in ac.waypoints]
        moves = np.hypot(np.diff(lat), np.diff(lon))
        _check(
            bool(np.all(moves > 0)),
            f"{p}.waypoints",
            "repeated position",
            "consecutive waypoints at different positions",
        )
    # a wind at or above an airspeed stalls that aircraft's progress: it never reaches its waypoint and
    # the run would end at max_duration_s with nothing detected
    slowest = min((wp.tas_kt, i, j) for i, ac in enumerate(sc.aircraft) for j, wp in enumerate(ac.waypoints))
    _check(
        sc.wind.speed_kt < slowest[0],
        f"{prefix}.wind.speed_kt",
        sc.wind.speed_kt,
        f"a wind slower than every true airspeed of the flight plans (the slowest: {slowest[0]:g} kt, "
        f"{prefix}.aircraft[{slowest[1]}].waypoints[{slowest[2]}])",
    )


def validate_vehicle(v: VehicleConf, prefix="vehicle"):
    types = available_types()
    _check(
        v.openap_type.lower() in types,
        f"{prefix}.openap_type",
        v.openap_type,
        "an OpenAP aircraft type, one of " + ", ".join(types),
    )
    _check(0 < v.max_bank_deg < 90, f"{prefix}.max_bank_deg", v.max_bank_deg, "a bank angle in (0, 90) deg")
    _positive(f"{prefix}.max_accel_mps2", v.max_accel_mps2)
    for name in ("v_min_kt", "v_max_kt", "max_climb_fpm", "max_descent_fpm", "ceiling_ft"):
        _optional_positive(f"{prefix}.{name}", getattr(v, name))
    if v.v_min_kt is not None and v.v_max_kt is not None:
        _check(v.v_min_kt < v.v_max_kt, f"{prefix}.v_min_kt", v.v_min_kt, f"less than v_max_kt ({v.v_max_kt})")


DETECTION_FIELDS = (
    "alerter_index",
    "lowc_score",
    "hysteresis_s",
    "persistence_s",
    "alerting_m",
    "alerting_n",
    "neighbours",
)
"""The detector's fields that the air and traffic kinds' detection stage reads and the safety kind does not."""


def validate_detector(d: DetectorConf, prefix="detector", detection: bool = True):
    """The detector's values; ``detection`` False (the safety kind): :data:`DETECTION_FIELDS` null."""
    for key in DETECTION_FIELDS:
        v = getattr(d, key)
        if detection:
            _check(v is not None, f"{prefix}.{key}", None, "a value (the detection stage reads it)")
        else:
            shown = "set" if key == "neighbours" and v is not None else v
            _check(v is None, f"{prefix}.{key}", shown, "null in the safety kind (its batch never reads it)")
    _positive(f"{prefix}.lookahead_s", d.lookahead_s)
    if detection:
        _non_negative(f"{prefix}.hysteresis_s", d.hysteresis_s)
        _non_negative(f"{prefix}.persistence_s", d.persistence_s)
        _check(
            1 <= d.alerting_m <= d.alerting_n,
            f"{prefix}.alerting_m",
            d.alerting_m,
            f"an M with 1 <= M <= alerting_n ({d.alerting_n})",
        )
    if d.kind == DetectorKind.dwc:
        _check(len(d.alerters) >= 1, f"{prefix}.alerters", len(d.alerters), "at least one alerter")
        if detection:
            _check(
                1 <= d.alerter_index <= len(d.alerters),
                f"{prefix}.alerter_index",
                d.alerter_index,
                f"an index in [1, {len(d.alerters)}]",
            )
        for a, al in enumerate(d.alerters):
            _check(len(al.levels) >= 1, f"{prefix}.alerters[{a}].levels", 0, "at least one level")
            _check(
                1 <= d.corrective_level <= len(al.levels),
                f"{prefix}.corrective_level",
                d.corrective_level,
                f"a level in [1, {len(al.levels)}]",
            )
            for k, lv in enumerate(al.levels):
                p = f"{prefix}.alerters[{a}].levels[{k}]"
                _positive(f"{p}.dthr_nmi", lv.dthr_nmi)
                _positive(f"{p}.zthr_ft", lv.zthr_ft)
                _non_negative(f"{p}.tthr_s", lv.tthr_s)
                _non_negative(f"{p}.tcoa_s", lv.tcoa_s)
                _positive(f"{p}.alerting_time_s", lv.alerting_time_s)
                _positive(f"{p}.early_alerting_time_s", lv.early_alerting_time_s)
                _check(
                    lv.region in ("NONE", "FAR", "MID", "NEAR"), f"{p}.region", lv.region, "one of NONE, FAR, MID, NEAR"
                )
    _check(d.ca is not None or d.kind != DetectorKind.ca, f"{prefix}.ca", None, "the conflict-alert parameters")
    if d.ca is not None:
        ca = d.ca
        _positive(f"{prefix}.ca.distance_nmi", ca.distance_nmi)
        _positive(f"{prefix}.ca.height_ft", ca.height_ft)
        _positive(f"{prefix}.ca.horizon_s", ca.horizon_s)
        _positive(f"{prefix}.ca.sample_s", ca.sample_s)
    if d.neighbours is not None:
        _positive(f"{prefix}.neighbours.thesis_cell_nmi", d.neighbours.thesis_cell_nmi)
    if d.sum is not None:
        _check(
            d.kind == DetectorKind.dwc,
            f"{prefix}.sum",
            "set",
            "null with a detector of kind ca (SUM is a DWC detector)",
        )
        for key in ("h_pos_z_score", "h_vel_z_score_min", "h_vel_z_score_max", "v_pos_z_score", "v_vel_z_score"):
            z = getattr(d.sum, key)
            _check(0.0 <= z <= 10.0, f"{prefix}.sum.{key}", z, "a z-score in [0, 10]")
        _non_negative(f"{prefix}.sum.h_vel_z_distance_nmi", d.sum.h_vel_z_distance_nmi)
