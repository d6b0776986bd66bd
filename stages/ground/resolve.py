"""resolve (ground): the direct path and the risk-minimised path.

The direct path is the straight line start -> goal.  The risk-minimised
path is the minimum-cost grid path (models.route) with cost
(lambda * P_fat|event + mu) * a / V per cell.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from config import ground
from config.errors import ConfigError
from formats import geodata
from models.ground import route


@dataclass(frozen=True)
class Paths:
    names: tuple[str, ...]
    xs: tuple[np.ndarray, ...]
    ys: tuple[np.ndarray, ...]


def endpoints(sc: ground.GroundScenarioConf, grid):
    x, y = geodata.to_crs([sc.start.lat_deg, sc.goal.lat_deg], [sc.start.lon_deg, sc.goal.lon_deg], sc.crs)
    inside = grid.contains(x, y)
    for k, name in enumerate(("start", "goal")):
        if not inside[k]:
            xmin, ymin, xmax, ymax = grid.bounds
            raise ConfigError(f"scenario.{name}: ({getattr(sc, name).lat_deg}, {getattr(sc, name).lon_deg}) is "
                              f"outside the map; expected a point inside {sc.region} "
                              f"({sc.crs} x {xmin:.0f}..{xmax:.0f}, y {ymin:.0f}..{ymax:.0f} m)")
    return x, y


def run(grid, risk, sc, vehicle: ground.UAVConf, solver: ground.RiskRouteConf) -> Paths:
    x, y = endpoints(sc, grid)
    rate = ground.weight_class_of(vehicle).failure_rate_per_h / 3600.0
    cost = route.traversal_cost(risk, grid.cell, vehicle.speed_mean_mps, rate, solver.time_weight_per_s)
    r, c = grid.index(x, y)
    cells = route.least_cost_path(cost, (r[0], c[0]), (r[1], c[1]), solver.fully_connected)
    px, py = grid.centre(cells[:, 0], cells[:, 1])
    # the path leaves from the start point itself and ends at the goal point
    px = np.r_[x[0], px[1:-1], x[1]]
    py = np.r_[y[0], py[1:-1], y[1]]
    return Paths(names=("direct", "risk_minimised"), xs=(np.array([x[0], x[1]]), px), ys=(np.array([y[0], y[1]]), py))
