"""Range checks of the ``surveillance`` group (:mod:`config.surveillance.schema`): each sensor's
fields, and the alerter the tracker's uncertainty is read by."""

from __future__ import annotations

from dataclasses import fields

from config.checks import expect as _check
from config.checks import non_negative as _non_negative
from config.checks import positive as _positive
from config.surveillance.schema import (
    _ADSB_ONLY,
    _NEEDS,
    _RANGING_ONLY,
    _REPORTED_ALTITUDE,
    ALTIMETRY_MODELS,
    NACP_EPU_M,
    NACV_H_MPS,
    SurveillanceConf,
    SurveillanceKind,
)


def _null_unless(c: SurveillanceConf, keys, usable: bool, prefix: str) -> None:
    """Each of ``keys`` null unless the sensor's kind uses it: an error the kind has not is refused."""
    if not usable:
        for key in keys:
            v = getattr(c, key)
            _check(v is None, f"{prefix}.{key}", v, f"null: surveillance kind {c.kind.value} has no such error")


def _together(c: SurveillanceConf, first: str, second: str, prefix: str) -> None:
    """Two fields that act only as a pair: both set or both null (the null one is named)."""
    a, b = getattr(c, first), getattr(c, second)
    missing = second if a is not None else first
    _check((a is None) == (b is None), f"{prefix}.{missing}", None, f"{first} and {second} together (or both null)")


def validate(c: SurveillanceConf, n_alerters: int, prefix: str = "surveillance", step_s: float = 1.0) -> None:
    """``step_s``: the time step the sensor is flown at (the safety kind's 1 s, the air kind's
    scenario.dt_s): a report interval that is not a whole number of steps is refused, not rounded."""
    if c.kind == SurveillanceKind.perfect:  # no sensor: every field but its alerter null
        for f in fields(c):
            if f.name not in ("name", "kind", "alerter_index"):
                v = getattr(c, f.name)
                _check(
                    v is None,
                    f"{prefix}.{f.name}",
                    "set" if f.name == "tracker" else v,
                    "null: perfect surveillance has no sensor",
                )
        _check_alerter(c, n_alerters, prefix)
        return
    for key in ("update_s", "range_nmi", "field_of_regard_az_deg", "field_of_regard_el_deg", "p_detect"):
        _check(getattr(c, key) is not None, f"{prefix}.{key}", None, f"a value for surveillance kind {c.kind.value}")
    for key in _NEEDS[c.kind]:
        _check(getattr(c, key) is not None, f"{prefix}.{key}", None, f"a value for surveillance kind {c.kind.value}")
    _positive(f"{prefix}.update_s", c.update_s)
    steps = c.update_s / step_s
    _check(
        steps >= 1 - 1e-9 and abs(steps - round(steps)) < 1e-9,
        f"{prefix}.update_s",
        c.update_s,
        f"a whole number of the {step_s:g} s steps the sensor is flown at",
    )
    _null_unless(c, ("latency_s",), c.kind == SurveillanceKind.adsb, prefix)
    if c.kind == SurveillanceKind.adsb:
        _check(c.latency_s is not None, f"{prefix}.latency_s", None, "a value for surveillance kind adsb")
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
    _null_unless(c, _ADSB_ONLY + ("nacp", "nacv"), c.kind == SurveillanceKind.adsb, prefix)
    _null_unless(c, ("range_sd_ft", "azimuth_sd_deg"), c.kind != SurveillanceKind.adsb, prefix)
    _null_unless(c, ("elevation_sd_deg",), c.kind == SurveillanceKind.radar, prefix)
    _null_unless(c, ("altitude_sd_ft",), c.kind != SurveillanceKind.radar, prefix)
    ranging = c.kind in (SurveillanceKind.radar, SurveillanceKind.active)
    _null_unless(c, _RANGING_ONLY, ranging, prefix)
    _null_unless(c, ("elevation_bias_max_deg",), c.kind == SurveillanceKind.radar, prefix)
    _null_unless(c, _REPORTED_ALTITUDE, c.kind in (SurveillanceKind.adsb, SurveillanceKind.active), prefix)
    if c.altimetry_error is not None:
        _check(
            c.altimetry_error in ALTIMETRY_MODELS,
            f"{prefix}.altimetry_error",
            c.altimetry_error,
            "one of " + ", ".join(ALTIMETRY_MODELS) + " (null: exact altitudes)",
        )
    if c.kind == SurveillanceKind.adsb:
        _together(c, "near_range_nmi", "p_detect_far", prefix)
        if c.near_range_nmi is not None:
            _check(
                0 < c.near_range_nmi <= c.range_nmi,
                f"{prefix}.near_range_nmi",
                c.near_range_nmi,
                f"a range in (0, range_nmi={c.range_nmi:g}] NM",
            )
            _check(0 < c.p_detect_far <= 1, f"{prefix}.p_detect_far", c.p_detect_far, "a probability in (0, 1]")
    for key, lo, top, what in (
        ("error_tau_s", 0.0, 3600.0, "a correlation time in (0, 3600] s (null: white)"),
        ("altitude_quantum_ft", 0.0, 500.0, "a step in (0, 500] ft (null: none)"),
        ("range_bias_max_ft", 0.0, 6076.0, "a half-width in [0, 6076] ft (null: none)"),
        ("azimuth_bias_max_deg", 0.0, 45.0, "a half-width in [0, 45] deg (null: none)"),
        ("elevation_bias_max_deg", 0.0, 45.0, "a half-width in [0, 45] deg (null: none)"),
        ("range_offset_ft", -6076.0, 6076.0, "an offset in [-6076, 6076] ft (null: none)"),
        ("min_range_ft", 0.0, 6076.0 * 10, "a range in [0, 60760] ft (null: none)"),
        ("azimuth_sd_nose_deg", 0.0, 45.0, "a standard deviation in [0, 45] deg (null: azimuth_sd_deg everywhere)"),
        ("nose_half_width_deg", 0.0, 180.0, "a half-width in (0, 180] deg"),
        ("azimuth_clip_sigmas", 0.0, 10.0, "a count of sigmas in (0, 10] (null: not clipped)"),
        ("field_of_regard_el_tilt_deg", -90.0, 90.0, "an elevation in [-90, 90] deg (null: 0)"),
    ):
        v = getattr(c, key)
        if v is not None:
            _check(lo <= v <= top, f"{prefix}.{key}", v, what)
    for key in ("error_tau_s", "altitude_quantum_ft", "nose_half_width_deg", "azimuth_clip_sigmas"):
        v = getattr(c, key)
        if v is not None:
            _check(v > 0, f"{prefix}.{key}", v, "a value above 0 (null: none)")
    if ranging:
        _together(c, "azimuth_sd_nose_deg", "nose_half_width_deg", prefix)
        if c.field_of_regard_el_tilt_deg is not None:
            _check(
                abs(c.field_of_regard_el_tilt_deg) + c.field_of_regard_el_deg / 2 <= 90.0,
                f"{prefix}.field_of_regard_el_tilt_deg",
                c.field_of_regard_el_tilt_deg,
                f"a tilt that keeps the field of regard ({c.field_of_regard_el_deg:g} deg high) within +-90 deg",
            )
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
    _check(
        abs(t.coast_s / step_s - round(t.coast_s / step_s)) < 1e-9,
        f"{prefix}.tracker.coast_s",
        t.coast_s,
        f"a whole number of the {step_s:g} s steps (a report's age is counted in steps)",
    )
    _check_alerter(c, n_alerters, prefix)


def _check_alerter(c: SurveillanceConf, n_alerters: int, prefix: str) -> None:
    _check(
        c.alerter_index is not None,
        f"{prefix}.alerter_index",
        None,
        "the detector's alerter for this sensor's intruders",
    )
    if c.alerter_index is not None:
        _check(
            1 <= c.alerter_index <= n_alerters,
            f"{prefix}.alerter_index",
            c.alerter_index,
            f"an alerter of the detector (1..{n_alerters}); the non-cooperative alerter 3 needs detector=do365b or do365b_sum",
        )
