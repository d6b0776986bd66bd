"""resolve (sea, on a risk event): COLREGs encounter and the starboard tangent waypoint."""
from __future__ import annotations

import numpy as np

from models import colregs

DEPENDS = (colregs,)


def avoidance_waypoint(own_pos, own_psi, own_speed, track_x, vehicle, solver):
    """(encounter type, tangent waypoint) against one tracked target."""
    psi_t = float(np.arctan2(track_x[3], track_x[2]))
    speed_t = float(np.hypot(track_x[2], track_x[3]))
    kind = colregs.classify(own_pos, own_psi, own_speed, track_x[:2], psi_t, speed_t)
    radius = vehicle.radius_m + solver.target_radius_m + solver.safety_boundary_m + solver.tangent_margin_m
    return kind, colregs.starboard_tangent(own_pos, track_x[:2], radius)
