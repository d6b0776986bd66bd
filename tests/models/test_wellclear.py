"""Unit tests of the DWC model on constructed encounters (no oracle needed)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from models import units as u
from models.air.wellclear import dwc as wc
from models.air.wellclear import ulps
from tests.helpers import PHASE_I


def ev(own, intr):
    own, intr = np.atleast_2d(own).astype(float), np.atleast_2d(intr).astype(float)
    s = tuple(own[:, k] - intr[:, k] for k in range(3))
    v = tuple(own[:, k] - intr[:, k] for k in range(3, 6))
    return wc.evaluate(s, v, PHASE_I)


def head_on(range_nmi, dz_ft=0.0, speed_kt=250.0):
    v = speed_kt * u.KT
    return [0, 0, 0, 0, v, 0], [0, range_nmi * u.NMI, dz_ft * u.FT, 0, -v, 0]


def test_head_on_entry_time_matches_closed_form():
    own, intr = head_on(10.0)
    r = ev(own, intr)
    closing = 500 * u.KT
    r0, D, T = 10 * u.NMI, 0.66 * u.NMI, 35.0
    # tau_mod(t) = (D^2 - r^2) / (-r * closing) = T  ->  r^2 - T closing r - D^2 = 0
    r_entry = (T * closing + np.sqrt((T * closing) ** 2 + 4 * D**2)) / 2
    assert r.levels[1].time_in[0] == pytest.approx((r0 - r_entry) / closing, abs=1e-9)
    assert r.levels[1].time_out[0] == pytest.approx((r0 + D) / closing, abs=1e-9)
    # entry at about 37.2 s: inside 55 s (corrective) but not 25 s (warning)
    assert r.alert_level[0] == 2 and r.wcs[0] == 2


def test_far_and_diverging_pairs_do_not_alert():
    own, intr = head_on(80.0)  # entry after 180 s lookahead
    assert ev(own, intr).alert_level[0] == 0
    own, intr = head_on(-3.0)  # intruder behind, moving away
    r = ev(own, intr)
    assert r.alert_level[0] == 0 and not r.levels[0].conflict[0]
    assert np.isinf(r.levels[0].time_in[0]) and r.levels[0].time_out[0] == -np.inf


@pytest.mark.parametrize("dz,expected", [(0, 3), (600, 1), (460, 1), (440, 3), (800, 0)])
def test_vertical_thresholds_select_the_level(dz, expected):
    own, intr = head_on(5.0, dz_ft=dz)  # entry ~ 0.7 s after... within 25 s
    assert ev(own, intr).alert_level[0] == expected


def test_current_violation_is_lowc_score_four():
    own, intr = head_on(0.3)
    r = ev(own, intr)
    assert r.wcv_violation[0] and r.wcs[0] == 4 and r.alert_level[0] == 3
    assert r.time_to_corrective[0] == 0.0


def test_zero_relative_velocity_inside_and_outside():
    inside = ev([0, 0, 0, 100, 0, 0], [0.3 * u.NMI, 0, 0, 100, 0, 0])
    assert inside.wcv_violation[0] and inside.levels[1].time_out[0] == pytest.approx(180.0)
    outside = ev([0, 0, 0, 100, 0, 0], [3 * u.NMI, 0, 0, 100, 0, 0])
    assert outside.alert_level[0] == 0 and np.isnan(outside.metrics.taumod[0])


def test_vertical_only_closure():
    # stacked, 2000 ft apart, closing at 2000 fpm: corrective volume (450 ft) entered after 46.5 s
    r = ev([0, 0, 0, 0, 0, 1000 * u.FPM], [0, 0, 2000 * u.FT, 0, 0, -1000 * u.FPM])
    assert r.levels[1].time_in[0] == pytest.approx((2000 - 450) / 2000 * 60, abs=1e-9)
    assert r.alert_level[0] == 2
    assert r.metrics.tcoa[0] == pytest.approx(60.0)


def test_almost_equals_follows_ulps():
    assert ulps.almost_equals(1.0, 1.0 + 1e-15)
    assert not ulps.almost_equals(1.0, 1.0 + 1e-9)
    assert ulps.almost_equals(0.0, 1e-14) and not ulps.almost_equals(0.0, 1e-12)
    assert not ulps.almost_equals(np.inf, 1e308) and not ulps.almost_equals(np.nan, np.nan)
    # PRECISION5 (the band hysteresis'): about 2.4e-4 relative, no near-zero rule
    assert ulps.almost_equal(1.0, 1.0 + 1e-5, ulps.PRECISION5, near_zero=False)
    assert not ulps.almost_equal(1.0, 1.001, ulps.PRECISION5, near_zero=False)
    assert not ulps.almost_equal(0.0, 1e-14, ulps.PRECISION5, near_zero=False)
    assert ulps.almost_equal(-5e-324, 5e-324, 2, near_zero=False)  # the count runs through zero: 2 ULPs apart
    assert not ulps.almost_equal(-5e-324, 5e-324, 1, near_zero=False)


@settings(max_examples=300, deadline=None)
@given(st.floats(allow_nan=True, allow_infinity=True), st.integers(-20000, 20000))
def test_the_array_and_the_scalar_almost_equals_agree(x, step):
    y = float(np.nextafter(x, np.inf)) if step > 0 else x
    for _ in range(min(abs(step), 3)):
        y = float(np.nextafter(y, np.inf))
    z = float(np.float64(x) + step * np.spacing(np.float64(x))) if np.isfinite(x) else x
    for b in (y, z, -x, 0.0):
        arr = ulps.almost_equals(np.array([x, x]), np.array([b, b]))
        assert bool(arr[0]) == bool(arr[1]) == ulps.almost_equal(x, b)


finite = st.floats(-2e4, 2e4, allow_nan=False)
speed = st.floats(-300, 300, allow_nan=False)


@settings(max_examples=300, deadline=None)
@given(finite, finite, st.floats(-600, 600), speed, speed, st.floats(-30, 30))
def test_levels_are_nested_and_violation_implies_conflict(sx, sy, sz, vx, vy, vz):
    r = wc.evaluate(
        (np.array([sx]), np.array([sy]), np.array([sz])), (np.array([vx]), np.array([vy]), np.array([vz])), PHASE_I
    )
    for lv in r.levels:
        assert np.isfinite(lv.time_in[0]) == bool(lv.conflict[0])
        if lv.conflict[0]:
            assert 0.0 <= lv.time_in[0] <= lv.time_out[0] <= 180.0
    # the preventive volume (700 ft) contains the corrective one (450 ft)
    assert not (r.levels[1].conflict[0] and not r.levels[0].conflict[0])
    assert 0 <= r.wcs[0] <= 4
    # the interval's midpoint is a violation of the volume (loss intervals are real)
    lv = r.levels[1]
    if lv.conflict[0] and lv.time_out[0] - lv.time_in[0] > 1e-3:
        t = 0.5 * (lv.time_in[0] + lv.time_out[0])
        s_t = (np.array([sx + vx * t]), np.array([sy + vy * t]), np.array([sz + vz * t]))
        assert wc.violation(s_t, (np.array([vx]), np.array([vy]), np.array([vz])), PHASE_I.levels[1])[0]
