"""Impact kernel, exposure, risk map and routing on small constructed maps."""

import numpy as np
import pytest

from models.ground import exposure, fatality, impact, riskmap, route
from models.ground.raster import Grid

PAPER = {"model": "casex", "alpha": 0.0397, "e0": 110.0}  # docs/models.md B: closed form, P_fat alpha and E0


def _draws(n=40000, wind=0.0, seed=3):
    return impact.draw(
        np.random.default_rng(seed),
        n,
        cd_mean=0.9,
        cd_sd=0.2,
        cd_min=0.05,
        speed_mean=18,
        speed_sd=2.5,
        vs_mean=0,
        vs_sd=1,
        height_mean=50,
        height_sd=5,
        wind_sigma=wind,
    )


def test_kernel_is_a_probability_and_weights_fatality():
    imp = impact.fall(_draws(), 3.75, 0.1, **PAPER)
    k = impact.kernel(imp, 20.0, None)
    assert k.p_fall.sum() == pytest.approx(1.0)
    assert np.all(k.k_fat <= k.p_fall + 1e-15) and k.k_fat.sum() == pytest.approx(imp.p_fat.mean())
    # uniform headings, no wind: the impact ring is centred on the failure point
    assert abs(imp.dx.mean()) < 0.5 and abs(imp.dy.mean()) < 0.5
    assert 30 < np.median(np.hypot(imp.dx, imp.dy)) < 55


def test_seeded_draws_are_reproducible():
    a = impact.fall(_draws(seed=9), 3.75, 0.1, **PAPER)
    b = impact.fall(_draws(seed=9), 3.75, 0.1, **PAPER)
    assert np.array_equal(a.dx, b.dx) and np.array_equal(a.energy, b.energy)


def test_fatality_curve():
    assert fatality.p_fatality(110.0, 0.0397, 110.0) == pytest.approx(0.5)
    assert fatality.p_fatality(0.0, 0.0397, 110.0) < 0.02 and fatality.p_fatality(300.0, 0.0397, 110.0) > 0.99
    assert fatality.exposed_area(3.75, 0.220464) == pytest.approx(0.826740)
    assert fatality.impact_energy(3.75, 20.0) == pytest.approx(750.0)


def test_risk_map_orientation_and_value():
    """A single exposed person: the risk at a failure cell equals the kernel at the offset to that person."""
    k = np.zeros((5, 5))
    k[1, 4] = 0.3  # impact 1 row north (row - 1) and 2 columns east of the failure point
    k[2, 2] = 0.1
    people = np.zeros((9, 9))
    people[4, 4] = 1.0
    r = riskmap.risk_map(people, 20.0, k, exposed_area=2.0)
    assert r[4, 4] == pytest.approx(0.1 * 2.0 / 400.0)
    assert r[5, 2] == pytest.approx(0.3 * 2.0 / 400.0)  # failure 1 south, 2 west of the person
    assert r.sum() == pytest.approx(0.4 * 2.0 / 400.0)


def test_risk_map_equals_direct_sum():
    rng = np.random.default_rng(0)
    people = rng.random((30, 40))
    k = rng.random((7, 7))
    r = riskmap.risk_map(people, 10.0, k, 1.0)
    half = 3
    pad = np.pad(people, half)
    direct = np.zeros_like(people)
    for dr in range(-half, half + 1):
        for dc in range(-half, half + 1):
            direct += k[dr + half, dc + half] * pad[half + dr : half + dr + 30, half + dc : half + dc + 40]
    assert np.allclose(r, direct / 100.0, rtol=1e-9, atol=1e-12)


def test_dasymetric_conserves_zone_populations_and_shelter():
    zone = np.array([[0, 1, 1], [2, 2, 1], [2, 0, 1]])
    pop = np.array([0.0, 300.0, 90.0])
    w = np.array([[5, 1, 2], [1, 2, 0.0], [0, 9, 1]]) + 0.0
    res = exposure.dasymetric(zone, pop, w)
    assert res[zone == 1].sum() == pytest.approx(300) and res[zone == 2].sum() == pytest.approx(90)
    assert res[zone == 0].sum() == 0
    exp = exposure.exposed(res, np.full(zone.shape, 0.5), np.ones(zone.shape), building_shelter=1.0)
    assert np.allclose(exp, 0.5 * res + 1.0)
    assert exposure.car_occupants(86400.0, 10.0, 20.0, 1.5) == pytest.approx(3.0)


def test_route_avoids_a_high_risk_block_and_path_risk_integrates():
    g = Grid(0.0, 1000.0, 10.0, 100, 100, "EPSG:5179")
    risk = np.full(g.shape, 1e-6)
    risk[20:80, 45:55] = 1.0  # a wall of risk between start and goal
    cost = route.traversal_cost(risk, g.cell, 18.0, 1e-4 / 3600, 1e-12)
    cells = route.least_cost_path(cost, (50, 10), (50, 90), True)
    assert not np.any((cells[:, 0] >= 20) & (cells[:, 0] < 80) & (cells[:, 1] >= 45) & (cells[:, 1] < 55))
    flat = np.full(g.shape, 2e-3)
    pr = route.path_risk([55.0, 855.0], [500.0, 500.0], g, flat, 20.0, 1e-4 / 3600, step=1.0)
    assert pr.length == pytest.approx(800.0) and pr.time == pytest.approx(40.0)
    assert pr.total == pytest.approx(1e-4 / 3600 * 40.0 * 2e-3, rel=1e-9)
