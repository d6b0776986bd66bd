"""The ground-risk trade-off study: the time-budget bisection and its routing window."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from models.ground.raster import Grid
from models.ground.route import RouteParams
from pipeline.studies import ground as gs

GRID = Grid(x0=0.0, y0=4000.0, cell=20.0, nrows=200, ncols=300, crs="EPSG:5179")
UAV = SimpleNamespace(speed_mean=18.0, failure_rate=1e-4 / 3600)
RP = RouteParams(time_weight=1e-10, fully_connected=True, sample_step=1.0)
PAIR = (1000.0, 2000.0, 5000.0, 2000.0)  # 4 km west -> east through the middle


def _city(band_half_width_m):
    """Low risk everywhere, a dense strip across the middle of the straight line (rows near y = 2000 m)
    that a detour of ``band_half_width_m`` north or south avoids."""
    risk = np.full(GRID.shape, 1e-3)
    x, y = GRID.centre(*np.indices(GRID.shape))
    risk[(np.abs(y - 2000.0) < band_half_width_m) & (np.abs(x - 3000.0) < 600.0)] = 1.0
    return risk


def test_a_detour_within_the_time_budget_cuts_the_risk():
    risk = _city(300.0)
    r = gs.reduction_at(GRID, risk, UAV, RP, PAIR, 1.22, 1000.0)
    assert r["route_time_s"] <= 1.22 * r["direct_time_s"] + 1e-9
    assert r["reduction"] > 20.0  # the strip holds almost all of the direct path's risk


def test_a_tighter_budget_never_gives_more_reduction():
    risk = _city(500.0)
    loose = gs.reduction_at(GRID, risk, UAV, RP, PAIR, 1.5, 1000.0)
    tight = gs.reduction_at(GRID, risk, UAV, RP, PAIR, 1.05, 1000.0)
    assert tight["route_time_s"] <= 1.05 * tight["direct_time_s"] + 1e-9
    assert loose["reduction"] >= tight["reduction"]


def test_the_window_holds_every_path_the_budget_allows():
    rs, cs = gs._window(GRID, *PAIR, 1.22, 0.0)
    b = 0.5 * 4000.0 * math.sqrt(1.22**2 - 1)  # semi-minor axis of the ellipse of path length 1.22 d
    rows, cols = GRID.index(np.array([1000.0, 5000.0]), np.array([2000.0 + b, 2000.0 - b]))
    assert rs.start <= rows[0] and rs.stop > rows[1]
    assert cs.start <= cols[0] and cs.stop > cols[1]
    assert rs.stop - rs.start < GRID.nrows  # and it is a window, not the whole map


def test_pairs_are_the_requested_distance_apart_on_populated_cells():
    populated = np.zeros(GRID.shape, bool)
    populated[20:180, 20:280] = True
    pairs = gs.draw_pairs(GRID, populated, 25, 2500.0, seed=4)
    assert len(pairs) == 25 and pairs == gs.draw_pairs(GRID, populated, 25, 2500.0, seed=4)
    for x0, y0, x1, y1 in pairs:
        assert math.hypot(x1 - x0, y1 - y0) == pytest.approx(2500.0)
        for x, y in ((x0, y0), (x1, y1)):
            r, c = GRID.index(np.array([x]), np.array([y]))
            assert populated[r[0], c[0]]


def test_bad_study_arguments_are_one_line_errors(capsys):
    assert gs.main(["--pairs", "0"]) == 2
    assert capsys.readouterr().err.strip() == "error: --pairs: expected an integer >= 1"
    assert gs.main(["--time-ratio", "0.9"]) == 2
    assert "--time-ratio" in capsys.readouterr().err
