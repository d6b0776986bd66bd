"""Range checks of the ``surveillance`` group (:mod:`config.surveillance.schema`): each sensor's
fields, and the alerter the tracker's uncertainty is read by."""

from __future__ import annotations

from config.checks import expect as _check
from config.checks import non_negative as _non_negative
from config.checks import positive as _positive
from config.surveillance.schema import (
    _ADSB_ONLY,
    _NEEDS,
    _RANGING_ONLY,
    NACP_EPU_M,
    NACV_H_MPS,
    SurveillanceConf,
    SurveillanceKind,
)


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
    if c.kind != SurveillanceKind.adsb:
        for key in _ADSB_ONLY:
            _check(
                getattr(c, key) is None,
                f"{prefix}.{key}",
                getattr(c, key),
                f"null: surveillance kind {c.kind.value} has no such error",
            )
    else:
        for key, top, what in (
            ("error_tau_s", 3600, "a correlation time in (0, 3600] s (null: white)"),
            ("altitude_quantum_ft", 500, "a step in (0, 500] ft (null: none)"),
        ):
            v = getattr(c, key)
            if v is not None:
                _check(0 < v <= top, f"{prefix}.{key}", v, what)
        _check(
            (c.near_range_nmi is None) == (c.p_detect_far is None),
            f"{prefix}.p_detect_far" if c.near_range_nmi is not None else f"{prefix}.near_range_nmi",
            c.p_detect_far if c.near_range_nmi is not None else c.near_range_nmi,
            "near_range_nmi and p_detect_far together (or both null)",
        )
        if c.near_range_nmi is not None:
            _check(
                0 < c.near_range_nmi <= c.range_nmi,
                f"{prefix}.near_range_nmi",
                c.near_range_nmi,
                f"a range in (0, range_nmi={c.range_nmi:g}] NM",
            )
            _check(0 < c.p_detect_far <= 1, f"{prefix}.p_detect_far", c.p_detect_far, "a probability in (0, 1]")
    ranging = c.kind in (SurveillanceKind.radar, SurveillanceKind.active)
    for key in _RANGING_ONLY + ("elevation_bias_sd_deg",):
        v = getattr(c, key)
        usable = ranging and (key != "elevation_bias_sd_deg" or c.kind == SurveillanceKind.radar)
        if not usable:
            _check(v is None, f"{prefix}.{key}", v, f"null: surveillance kind {c.kind.value} has no such error")
        elif v is not None:
            top = 6076.0 if key.endswith("_ft") else 45.0
            _check(0 <= v <= top, f"{prefix}.{key}", v, f"a value in [0, {top:g}] (null: none)")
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
