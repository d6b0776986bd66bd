"""resolve (sea, on a risk event): COLREGs encounter and the starboard tangent waypoint.

A target abaft the beam (relative bearing 90-270 deg, e.g. a give-way ship
closing from the port quarter that does not act, Rule 17) has no useful
tangent point ahead: the waypoint then lies ``2 R_s`` ahead to starboard,
45 deg off the own heading.
"""

from __future__ import annotations

import numpy as np

from models.sea import colregs


def encounter_of(own_pos, own_psi, own_speed, track_x) -> str:
    """The COLREGs encounter type of one tracked target (x, y, vx, vy) from the own ship's view."""
    return colregs.classify(
        own_pos,
        own_psi,
        own_speed,
        track_x[:2],
        float(np.arctan2(track_x[3], track_x[2])),
        float(np.hypot(track_x[2], track_x[3])),
    )


def avoidance_waypoint(own_pos, own_psi, own_speed, track_x, avoid: colregs.AvoidanceParams):
    """(encounter type, tangent waypoint) against one tracked target."""
    kind = encounter_of(own_pos, own_psi, own_speed, track_x)
    radius = avoid.clearance + avoid.tangent_margin_m
    beta = colregs.relative_bearing(own_pos, own_psi, track_x[:2])
    if 90.0 <= beta <= 270.0:
        a = own_psi + np.pi / 4
        return kind, np.asarray(own_pos, float) + 2 * radius * np.array([np.cos(a), np.sin(a)])
    return kind, colregs.starboard_tangent(own_pos, track_x[:2], radius)
