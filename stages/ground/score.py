"""score (ground): risk per operation and flight time of every path (paper Tables 4, 5)."""
from __future__ import annotations

from config import ground
from models.ground import route


def run(paths, grid, risk, vehicle: ground.UAVConf, solver: ground.RiskRouteConf) -> dict:
    rate = ground.weight_class_of(vehicle).failure_rate_per_h / 3600.0
    return {name: route.path_risk(xs, ys, grid, risk, vehicle.speed_mean_mps, rate, solver.sample_step_m)
            for name, xs, ys in zip(paths.names, paths.xs, paths.ys)}
