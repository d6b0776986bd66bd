"""Flight paths over a ground risk map (docs/models.md B, paper eq. 1, Figs. 12-13, Tables 4-5).

Risk of one operation along a path flown at speed V with failure rate
lambda (per second):

    Risk = sum over path samples of P_event * P_fat|event,   P_event = lambda * ds / V

Risk-minimised path: a minimum-cost path on the grid (scikit-image
``MCP_Geometric``, 8-connected, diagonal steps weighted by sqrt 2) with the
per-cell traversal cost (lambda * P_fat|event + mu) * a / V, i.e. risk plus
mu fatalities per second of flight time; mu is the named trade-off weight.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RouteParams:
    """The routing trade-off (built by ``config.ground.models.route_of``)."""

    time_weight: float  # fatalities one second of flight is worth
    fully_connected: bool  # 8-connected grid moves
    sample_step: float  # m, sampling step of the risk along a path


def least_cost_path(cost, start, goal, fully_connected):
    """Cells (row, col) of the minimum-cost path from ``start`` to ``goal``.

    Parameters
    ----------
    cost : numpy.ndarray
        The cost of crossing each cell.
    start, goal : tuple of int
        (row, col) of the end points.
    fully_connected : bool
        8-neighbour moves (else 4).

    Returns
    -------
    numpy.ndarray
        int (k, 2): the path's cells from start to goal (scikit-image's geometric MCP).
    """
    from skimage.graph import MCP_Geometric  # lazy: start-up (skimage about 0.1 s to import), only this path needs it

    mcp = MCP_Geometric(cost, fully_connected=fully_connected)
    mcp.find_costs(starts=[tuple(start)], ends=[tuple(goal)])
    return np.array(mcp.traceback(tuple(goal)))


def traversal_cost(risk, cell, speed, rate_per_s, time_weight_per_s):
    """The cost of crossing a cell: (failure rate x risk + time weight) x the time in the cell.

    Parameters
    ----------
    risk : numpy.ndarray
        P_fat|event per cell.
    cell : float
        The cell's side (m).
    speed : float
        The ground speed (m/s).
    rate_per_s : float
        The failure rate (events per second of flight).
    time_weight_per_s : float
        Fatalities one second of flight is worth.

    Returns
    -------
    numpy.ndarray
        Expected fatalities plus the time's worth, per cell crossed.
    """
    return (rate_per_s * risk + time_weight_per_s) * cell / speed


@dataclass(frozen=True)
class PathRisk:
    s: np.ndarray  # distance along the path at each sample, m
    x: np.ndarray
    y: np.ndarray
    risk: np.ndarray  # P_event * P_fat|event of each sample
    total: float  # fatalities per operation
    length: float  # m
    time: float  # s


def along(xs, ys, step):
    """Points every ``step`` metres (sample midpoints) along a polyline.

    Parameters
    ----------
    xs, ys : numpy.ndarray
        The polyline's vertices (m).
    step : float
        The sample spacing (m), shortened to divide the length evenly.

    Returns
    -------
    tuple
        The samples' distances along the path, x, y (m), the spacing used and the length (m).
    """
    seg = np.hypot(np.diff(xs), np.diff(ys))
    cum = np.r_[0.0, np.cumsum(seg)]
    length = cum[-1]
    n = max(int(np.ceil(length / step)), 1)
    ds = length / n
    s = (np.arange(n) + 0.5) * ds
    return s, np.interp(s, cum, xs), np.interp(s, cum, ys), ds, length


def path_risk(xs, ys, grid, risk, speed, rate_per_s, step) -> PathRisk:
    """The fatalities a flight along the polyline expects: the risk map sampled along it, each sample
    weighted by the failure rate times its time of flight.

    Parameters
    ----------
    xs, ys : array_like
        The path's vertices in the grid's CRS (m).
    grid : Grid
        The risk map's grid.
    risk : numpy.ndarray
        P_fat|event per cell (0 outside the grid).
    speed : float
        Ground speed (m/s).
    rate_per_s : float
        Failure rate per second of flight.
    step : float
        Sample spacing (m).

    Returns
    -------
    PathRisk
        Per sample its place and risk; the total, the length (m) and the time (s).
    """
    s, x, y, ds, length = along(np.asarray(xs, float), np.asarray(ys, float), step)
    r, c = grid.index(x, y)
    inside = (r >= 0) & (r < grid.nrows) & (c >= 0) & (c < grid.ncols)
    val = np.zeros(len(s))
    val[inside] = risk[r[inside], c[inside]]
    per = rate_per_s * (ds / speed) * val
    return PathRisk(s=s, x=x, y=y, risk=per, total=float(per.sum()), length=float(length), time=float(length / speed))
