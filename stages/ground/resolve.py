"""resolve (ground): the direct path and the risk-minimised path.

The direct path is the straight line start -> goal.  The risk-minimised
path is the minimum-cost grid path (models.ground.route) with cost
(lambda * P_fat|event + mu) * a / V per cell.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from config.errors import ConfigError
from formats import geodata
from models.ground import route
from models.ground.vehicle import UAV


@dataclass(frozen=True)
class Paths:
    names: tuple[str, ...]
    xs: tuple[np.ndarray, ...]
    ys: tuple[np.ndarray, ...]


def endpoints(ends: dict, grid):
    """Start and goal on the grid's plane; an error naming the field when one lies off the map."""
    (lat0, lon0), (lat1, lon1) = ends["start"], ends["goal"]
    x, y = geodata.to_crs([lat0, lat1], [lon0, lon1], ends["crs"])
    inside = grid.contains(x, y)
    for k, name in enumerate(("start", "goal")):
        if not inside[k]:
            xmin, ymin, xmax, ymax = grid.bounds
            raise ConfigError(
                f"scenario.{name}: {ends[name]} is outside the map; expected a point inside "
                f"{ends['region']} ({ends['crs']} x {xmin:.0f}..{xmax:.0f}, y {ymin:.0f}..{ymax:.0f} m)"
            )
    return x, y


def run(grid, risk, ends: dict, uav: UAV, rp: route.RouteParams) -> Paths:
    x, y = endpoints(ends, grid)
    cost = route.traversal_cost(risk, grid.cell, uav.speed_mean, uav.failure_rate, rp.time_weight)
    r, c = grid.index(x, y)
    cells = route.least_cost_path(cost, (r[0], c[0]), (r[1], c[1]), rp.fully_connected)
    px, py = grid.centre(cells[:, 0], cells[:, 1])
    # the path leaves from the start point itself and ends at the goal point
    px = np.r_[x[0], px[1:-1], x[1]]
    py = np.r_[y[0], py[1:-1], y[1]]
    return Paths(names=("direct", "risk_minimised"), xs=(np.array([x[0], x[1]]), px), ys=(np.array([y[0], y[1]]), py))
