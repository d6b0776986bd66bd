"""Ballistic descent: casex closed form (oracle), coupled ODE, physical limits."""

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from models.ground import descent
from pipeline.replay import cli as replay
from tests.conftest import SHARED

ORACLE = SHARED / "oracle" / "ground_risk" / "casex_ballistic.csv"


@pytest.fixture(scope="module")
def casex_rows():
    if not ORACLE.is_file():
        pytest.skip("shared/oracle not present")
    return pd.read_csv(ORACLE)


def test_closed_form_matches_casex(casex_rows, tmp_path):
    out = tmp_path / "d.csv"
    assert replay.main(["descent", str(ORACLE), "--out", str(out)]) == 0
    got = pd.read_csv(out)
    for ours, ref in (
        ("distance_m", "distance_m"),
        ("time_s", "time_s"),
        ("speed_mps", "speed_mps"),
        ("angle_deg", "angle_deg"),
    ):
        rel = np.abs(got[ours] - casex_rows[ref]) / np.abs(casex_rows[ref])
        assert rel.max() <= 1e-6, ours
    r = casex_rows
    imp = descent.closed_form(r.mass_kg, r.area_m2, r.cd, r.height_m, r.vx_mps, r.vy_down_mps)
    assert np.allclose(imp.vx, r.vx_impact_mps, rtol=1e-6) and np.allclose(imp.vy, r.vy_impact_mps, rtol=1e-6)
    gam = descent.terminal_speed(r.mass_kg, r.area_m2, r.cd)
    assert np.allclose(gam, r.terminal_velocity_mps, rtol=1e-9)


def test_ode_option_matches_integration_and_stays_near_casex(casex_rows, tmp_path):
    out = tmp_path / "o.csv"
    assert replay.main(["descent", str(ORACLE), "--out", str(out), "--model", "ode"]) == 0
    got = pd.read_csv(out)
    r = casex_rows
    assert np.allclose(got.distance_m, r.ode_distance_m, rtol=1e-7)
    assert np.allclose(got.time_s, r.ode_time_s, rtol=1e-7)
    gap = np.abs(got.distance_m - r.distance_m) / r.distance_m
    assert 0.005 < gap.max() < 0.08  # "a few per cent, up to about 7 %"


def test_batch_rk4_equals_adaptive_ode(casex_rows):
    r = casex_rows
    a = descent.ode(r.mass_kg, r.area_m2, r.cd, r.height_m, r.vx_mps, r.vy_down_mps)
    b = descent.ode_batch(r.mass_kg, r.area_m2, r.cd, r.height_m, r.vx_mps, r.vy_down_mps)
    assert np.allclose(a.distance, b.distance, rtol=1e-5) and np.allclose(a.time, b.time, rtol=1e-6)


@settings(max_examples=60, deadline=None)
@given(h=st.floats(5, 200), vx=st.floats(1, 40), vy=st.floats(-3, 3))
def test_vanishing_drag_is_the_vacuum_parabola(h, vx, vy):
    vy = min(vy, vx)
    imp = descent.closed_form(3.75, 1e-9, 0.9, h, vx, vy)
    t = (-vy + np.sqrt(vy**2 + 2 * descent.G * h)) / descent.G  # y down: h = vy t + g t^2 / 2
    assert imp.time == pytest.approx(t, rel=1e-4)
    assert imp.distance == pytest.approx(vx * t, rel=1e-4)


def test_high_fall_approaches_terminal_speed():
    imp = descent.closed_form(3.75, 0.1, 0.9, 2000.0, 18.0, 0.0)
    assert imp.speed == pytest.approx(descent.terminal_speed(3.75, 0.1, 0.9), rel=1e-3)
    assert imp.angle == pytest.approx(np.pi / 2, abs=1e-3)


def test_higher_release_falls_longer_and_farther():
    h = np.linspace(10, 120, 12)
    imp = descent.closed_form(3.75, 0.1, 0.9, h, 18.0, 0.5)
    assert np.all(np.diff(imp.time) > 0) and np.all(np.diff(imp.distance) > 0)
