"""Fast-time simulation: point-mass limits, fly-by guidance, shared clock."""

import numpy as np
import pytest

from models import units as u
from models.air.flight import aircraft, fts, guidance
from models.geo import Box, PlaneProjection, TangentPlane

PERF = aircraft.from_openap("b788", max_bank=25 * u.DEG, max_accel=0.5)


def routes(*legs):
    """legs: per aircraft a list of (x_nmi, y_nmi, alt_ft, tas_kt)."""
    n, w = len(legs), max(len(r) for r in legs)
    arr = {k: np.full((n, w), np.nan) for k in "xyht"}
    for i, r in enumerate(legs):
        r = np.array(r, float)
        arr["x"][i, : len(r)], arr["y"][i, : len(r)] = r[:, 0] * u.NMI, r[:, 1] * u.NMI
        arr["h"][i, : len(r)], arr["t"][i, : len(r)] = r[:, 2] * u.FT, r[:, 3] * u.KT
    return guidance.Routes(x=arr["x"], y=arr["y"], h=arr["h"], tas=arr["t"], count=np.array([len(r) for r in legs]))


def test_openap_envelope_is_used():
    vmin, vmax = PERF.speed_limits(np.array([10000 * u.FT, 35000 * u.FT]))
    assert 400 < vmax[1] / u.KT < 560 and vmin[0] / u.KT < 250
    assert 5 < PERF.max_climb < 20 and 5 < PERF.max_descent < 20
    with pytest.raises(KeyError):
        aircraft.from_openap("zz99", max_bank=0.4, max_accel=0.5)


def test_straight_leg_distance_and_level_flight():
    r = routes([(0, 0, 30000, 400), (100, 0, 30000, 400)])
    tr = fts.simulate(["A"], r, [PERF], 1.0, 200.0)
    assert tr.x[100, 0] == pytest.approx(400 * u.KT * 100, rel=1e-9)
    assert np.allclose(tr.h[:, 0], 30000 * u.FT)


def test_turn_respects_bank_limit_and_flies_by():
    r = routes([(0, 0, 30000, 400), (40, 0, 30000, 400), (40, -40, 30000, 400)])
    tr = fts.simulate(["A"], r, [PERF], 1.0, 1000.0)
    ok = np.isfinite(tr.trk[:, 0])
    dpsi = np.abs(np.angle(np.exp(1j * np.diff(tr.trk[ok, 0]))))
    rate_max = u.G0 * np.tan(25 * u.DEG) / (400 * u.KT)
    assert dpsi.max() <= rate_max * 1.0 + 1e-12
    bank = np.degrees(np.arctan(dpsi * 400 * u.KT / u.G0))
    assert bank.max() == pytest.approx(25.0, abs=0.01)  # it does use the full bank
    # fly-by: the corner is cut, never overflown
    dist_corner = np.hypot(tr.x[ok, 0] - 40 * u.NMI, tr.y[ok, 0])
    assert dist_corner.min() > 0.3 * u.NMI
    # reaches the end and leaves the simulation
    last = np.flatnonzero(ok)[-1]
    assert np.hypot(tr.x[last, 0] - 40 * u.NMI, tr.y[last, 0] + 40 * u.NMI) < 400 * u.KT * 1.0 + 1
    assert not ok[-1] or last == len(tr.t) - 1


def test_speed_and_climb_limits():
    r = routes([(0, 0, 20000, 300), (60, 0, 30000, 380)])
    tr = fts.simulate(["A"], r, [PERF], 1.0, 900.0)
    ok = np.isfinite(tr.tas[:, 0])
    assert np.abs(np.diff(tr.tas[ok, 0])).max() <= 0.5 + 1e-12
    assert tr.vs[ok, 0].max() <= PERF.max_climb + 1e-12
    # the steady-path command reaches the waypoint altitude near the waypoint
    last = np.flatnonzero(ok)[-1]
    assert abs(tr.h[last, 0] - 30000 * u.FT) < 60 * u.FT


def test_shared_clock_does_not_couple_aircraft():
    a = [(0, 0, 30000, 400), (50, 10, 31000, 420)]
    b = [(20, -30, 25000, 300), (-10, 40, 25000, 280), (-40, 40, 26000, 300)]
    both = fts.simulate(["A", "B"], routes(a, b), [PERF, PERF], 1.0, 2000.0)
    alone = fts.simulate(["B"], routes(b), [PERF], 1.0, 2000.0)
    k = min(len(both.t), len(alone.t))
    assert np.allclose(both.x[:k, 1], alone.x[:k, 0], equal_nan=True)
    assert np.allclose(both.h[:k, 1], alone.h[:k, 0], equal_nan=True)


def test_lcc_round_trip_and_scale():
    p = PlaneProjection(Box(30.0, 38.633333, 124.0, 133.65))
    lat, lon = np.array([36.62521, 37.40588]), np.array([128.3375, 125.8568])
    x, y = p.forward(lat, lon)
    lat2, lon2 = p.inverse(x, y)
    assert np.allclose(lat, lat2, atol=1e-9) and np.allclose(lon, lon2, atol=1e-9)
    # plane distance within 0.5 % of the geodesic over 120 nmi
    from pyproj import Geod

    _, _, dist = Geod(ellps="WGS84").inv(lon[0], lat[0], lon[1], lat[1])
    assert np.hypot(*(np.diff(x), np.diff(y))).item() == pytest.approx(dist, rel=5e-3)


def test_tangent_plane_is_orthographic():
    tp = TangentPlane(40.0, -74.0)
    x, y = tp.forward(np.array([40.0]), np.array([-74.0]))
    assert abs(x[0]) < 1e-6 and abs(y[0]) < 1e-6
    x, y = tp.forward(np.array([41.0]), np.array([-74.0]))  # 60 nmi north, foreshortened
    assert abs(x[0]) < 1e-6 and y[0] == pytest.approx(np.sin(np.radians(1.0)) * 1852 * 60 * 180 / np.pi)


def test_a_crosswind_is_crabbed_into_and_the_route_is_kept():
    """A 50 kt wind from the north across an eastbound leg: the heading points into the wind by
    asin(50/400), the ground track stays on the leg, the ground speed is sqrt(400^2 - 50^2) kt."""
    r = routes([(0, 0, 30000, 400), (100, 0, 30000, 400)])
    wind = (0.0, -50 * u.KT)  # blowing toward the south
    tr = fts.simulate(["A"], r, [PERF], 1.0, 600.0, wind)
    k = 300
    assert np.degrees(tr.trk[k, 0]) == pytest.approx(90 - np.degrees(np.arcsin(50 / 400)), abs=1e-6)
    vx, vy, _ = tr.velocity()
    assert abs(vy[k, 0]) < 1e-9 and abs(tr.y[k, 0]) < 1.0  # on the leg
    assert np.hypot(vx[k, 0], vy[k, 0]) / u.KT == pytest.approx(np.sqrt(400**2 - 50**2), rel=1e-9)
    air = tr.air_relative(tr.stacked())
    assert np.hypot(air[k, 0, 3], air[k, 0, 4]) / u.KT == pytest.approx(400.0, rel=1e-9)  # airspeed


def test_a_headwind_slows_the_ground_speed_and_still_reaches_the_end():
    r = routes([(0, 0, 30000, 400), (30, 0, 30000, 400)])
    calm = fts.simulate(["A"], r, [PERF], 1.0, 1200.0)
    head = fts.simulate(["A"], r, [PERF], 1.0, 1200.0, (-60 * u.KT, 0.0))
    assert len(head.t) > len(calm.t)  # later at the end of the leg
    assert len(head.t) * 340 == pytest.approx(len(calm.t) * 400, rel=0.02)


def test_a_turn_rate_limit_and_a_vertical_acceleration_bound_the_point_mass():
    """pointmass.step: the turn at min(bank-limited rate, turn-rate limit), the vertical speed moving
    at the vertical acceleration; without them the bank alone limits the turn and vs is flown at once."""
    import numpy as np

    from models.air.flight import pointmass

    s = pointmass.State(*(np.zeros(1) for _ in range(3)), np.zeros(1), np.full(1, 60.0), np.zeros(1))
    one = lambda x: np.array([x])  # noqa: E731
    base = dict(max_bank=np.radians(one(30.0)), max_accel=one(1.0), max_climb=one(20.0), max_descent=one(20.0))
    free = pointmass.step(s, np.radians([90.0]), [60.0], [10.0], pointmass.Limits(**base), ([30.0], [100.0]), 1.0)
    assert np.isclose(free.trk[0], pointmass.max_turn_rate(60.0, np.radians(30.0))) and free.vs[0] == 10.0
    lim = pointmass.Limits(**base, max_turn_rate=np.radians(one(3.0)), max_vs_accel=one(2.0))
    cap = pointmass.step(s, np.radians([90.0]), [60.0], [10.0], lim, ([30.0], [100.0]), 1.0)
    assert np.isclose(cap.trk[0], np.radians(3.0)) and np.isclose(cap.vs[0], 2.0)
