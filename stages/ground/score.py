"""score (ground): risk per operation and flight time of every path (paper Tables 4, 5)."""

from __future__ import annotations

from models.ground import route
from models.ground.vehicle import UAV


def run(paths, grid, risk, uav: UAV, rp: route.RouteParams) -> dict:
    return {
        name: route.path_risk(xs, ys, grid, risk, uav.speed_mean, uav.failure_rate, rp.sample_step)
        for name, xs, ys in zip(paths.names, paths.xs, paths.ys)
    }
