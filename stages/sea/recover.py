"""recover (sea, every step in avoidance): the event trigger back to the global path.

Return when the own ship is inside ``tangent_reached_m`` of the tangent
waypoint, or when the risk has cleared (and, with
``return_requires_diverging``, the target is past its CPA and at least
``return_clear_range_m`` away - without that margin, PDAF noise on a slow
overtaking makes the trigger chatter).
"""
from __future__ import annotations

import numpy as np


def should_return(own_pos, waypoint, risk_now, t_cpa, rng, avoid) -> str | None:
    if np.linalg.norm(np.asarray(own_pos) - waypoint) <= avoid.tangent_reached_m:
        return "tangent waypoint reached"
    if not risk_now and (not avoid.return_requires_diverging or (t_cpa < 0 and rng >= avoid.return_clear_range_m)):
        return "risk cleared"
    return None
