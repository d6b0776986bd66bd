"""score (ground): risk per operation and flight time of every path (paper Tables 4, 5)."""
from __future__ import annotations

from models import route
from pipeline import schema_ground



def run(paths, grid, risk, vehicle: schema_ground.UAVConf, solver: schema_ground.RiskRouteConf) -> dict:
    rate = schema_ground.weight_class_of(vehicle).failure_rate_per_h / 3600.0
    return {name: route.path_risk(xs, ys, grid, risk, vehicle.speed_mean_mps, rate, solver.sample_step_m)
            for name, xs, ys in zip(paths.names, paths.xs, paths.ys)}
