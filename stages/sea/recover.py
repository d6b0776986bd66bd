"""recover (sea, every step in avoidance): the event trigger back to the global path.

Return when the own ship is inside ``tangent_reached_m`` of the tangent
waypoint, or when the risk has cleared (and, with
``return_requires_diverging``, the target is past its CPA and at least
``return_clear_range_m`` away - without that margin, PDAF noise on a slow
overtaking makes the trigger chatter).

With ``return_checks_course``, the return is checked first: on the course it
would take (own speed toward the global waypoint), the risk test of the detect
stage is run for every other target; one at risk there (the smallest t_cpa)
takes over the avoidance instead of the return, so the own ship does not turn
back into a target it was not yet avoiding.
"""

from __future__ import annotations

import numpy as np

from stages.sea import detect


def should_return(own_pos, waypoint, risk_now, t_cpa, rng, avoid) -> str | None:
    if np.linalg.norm(np.asarray(own_pos) - waypoint) <= avoid.tangent_reached_m:
        return "tangent waypoint reached"
    if not risk_now and (not avoid.return_requires_diverging or (t_cpa < 0 and rng >= avoid.return_clear_range_m)):
        return "risk cleared"
    return None


def course_blocker(own_pos, own_speed, goal, tracks, current, avoid) -> int | None:
    """The target (index) other than ``current`` at risk on the course toward ``goal`` at
    ``own_speed`` (the smallest t_cpa), None when that course is clear or the check is off."""

    if not avoid.return_checks_course:
        return None
    d = np.asarray(goal, float) - np.asarray(own_pos, float)
    dist = float(np.linalg.norm(d))
    if dist <= 1e-9:
        return None
    psi = float(np.arctan2(d[1], d[0]))
    rk = detect.risks(own_pos, own_speed * d / dist, tracks, avoid, own_psi=psi)
    at = [j for j in range(len(rk)) if j != current and rk[j][0]]
    return min(at, key=lambda q: rk[q][1]) if at else None
