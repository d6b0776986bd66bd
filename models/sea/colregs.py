"""COLREGs encounter classification, collision risk and the starboard tangent waypoint.

Positions x north / y east (m); headings clockwise from north (rad).

Risk (docs/models.md C): with relative position p = p_A - p_B and velocity w = v_A - v_B,
t_cpa = -p.w/|w|^2, d_cpa = |p + w t_cpa|, R = |p|;
risk iff R <= D_th or (d_cpa <= D_cpa and 0 <= t_cpa <= T_cpa).

Encounter (Rules 13-17), from the own ship's view: relative bearing beta of
the target from the own bow and aspect alpha of the own ship from the
target's bow, both clockwise in [0, 360) deg:

* head-on (Rule 14): |beta| <= 22.5 and |alpha| <= 22.5 (folded to +-180);
* overtaking (Rule 13, own ship gives way): alpha in [112.5, 247.5] and the
  own ship is faster;
* being overtaken (own ship stands on): beta in [112.5, 247.5], target faster;
* crossing (Rule 15): target on the starboard side, beta in (0, 112.5): give
  way; on the port side, beta in (247.5, 360): stand on (Rule 17).

Rule 17: against a target for which the own ship stands on (crossing
stand-on, being overtaken), a non-cooperative give-way target never acts;
the own ship then acts alone once the time to the clearance circle
(r_own + r_target + S_b, on straight courses) falls to ``stand_on_act_s``
with d_cpa <= D_cpa.  Timing on the circle rather than on the CPA keeps the
lead when the closure is slow (a target overtaking at 0.2 m/s relative
reaches the circle long before its CPA).

Give-way action is a turn to starboard toward the right tangent point of the
circle of radius R_s around the target (eqs. 22-25):
  D = |p_B - p_A|, theta = bearing A->B, alpha_t = asin(R_s / D),
  waypoint = p_A + sqrt(D^2 - R_s^2) * (cos(theta + alpha_t), sin(theta + alpha_t)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

HEAD_ON = "head_on"
OVERTAKING = "overtaking"
OVERTAKEN = "overtaken"
GIVE_WAY = "crossing_give_way"
STAND_ON = "crossing_stand_on"
GIVE_WAY_TYPES = (HEAD_ON, OVERTAKING, GIVE_WAY)


def cpa(pa, va, pb, vb):
    """(t_cpa, d_cpa, range) of ships A and B (2-vectors).

    Parameters
    ----------
    pa, va, pb, vb : array_like
        Positions (m) and velocities (m/s) of ships A and B (2-vectors, x north, y east).

    Returns
    -------
    tuple of float
        The time of closest approach on straight courses (s; negative when past, 0 without relative
        motion), the distance then (m) and the range now (m).
    """
    p = np.asarray(pa, float) - np.asarray(pb, float)
    w = np.asarray(va, float) - np.asarray(vb, float)
    ww = float(w @ w)
    t = -float(p @ w) / ww if ww > 0 else 0.0
    return t, float(np.linalg.norm(p + w * t)), float(np.linalg.norm(p))


def time_to_range(pa, va, pb, vb, radius):
    """First time (s) at which ships A and B come within ``radius`` on straight courses: 0 when already
    inside, inf when they never do (|p + w t| = radius, the earlier root).

    Parameters
    ----------
    pa, va, pb, vb : array_like
        Positions (m) and velocities (m/s) of ships A and B (2-vectors, x north, y east).
    radius : float
        The range (m).

    Returns
    -------
    float
        The time (s): 0 inside, inf never.
    """
    p = np.asarray(pa, float) - np.asarray(pb, float)
    w = np.asarray(va, float) - np.asarray(vb, float)
    c = float(p @ p) - radius * radius
    if c <= 0.0:
        return 0.0
    a, b = float(w @ w), 2.0 * float(p @ w)
    disc = b * b - 4.0 * a * c
    if a == 0.0 or disc < 0.0 or b >= 0.0:
        return np.inf
    return (-b - np.sqrt(disc)) / (2.0 * a)


def at_risk(pa, va, pb, vb, d_cpa_max, t_cpa_max, d_th):
    """The collision-risk test of the own ship A against target B (paper eqs.): the range within
    ``d_th``, or a closest approach within ``d_cpa_max`` that is ahead and within ``t_cpa_max``.

    Parameters
    ----------
    pa, va, pb, vb : array_like
        Positions (m) and velocities (m/s) of ships A and B (2-vectors, x north, y east).
    d_cpa_max : float
        The DCPA limit (m).
    t_cpa_max : float
        The TCPA limit (s).
    d_th : float
        The range that is a risk in any case (m).

    Returns
    -------
    bool
        The pair is at risk.
    """
    t, d, r = cpa(pa, va, pb, vb)
    return r <= d_th or (d <= d_cpa_max and 0.0 <= t <= t_cpa_max)


def _bearing(frm, to):
    d = np.asarray(to, float) - np.asarray(frm, float)
    return np.arctan2(d[1], d[0])


def _deg360(a):
    return float(np.degrees(a) % 360.0)


def relative_bearing(p_own, psi_own, p_tgt):
    """The bearing of the target from the own ship's bow.

    Parameters
    ----------
    p_own, p_tgt : array_like
        Positions (m, x north, y east).
    psi_own : float
        The own ship's heading (rad, clockwise from north).

    Returns
    -------
    float
        The relative bearing in [0, 360) deg, clockwise from the bow.
    """
    return _deg360(_bearing(p_own, p_tgt) - psi_own)


def classify(p_own, psi_own, speed_own, p_tgt, psi_tgt, speed_tgt) -> str:
    """The COLREGs encounter of the own ship with a target, from the two relative bearings: head-on
    (each within 22.5 deg of the other's bow, Rule 14), overtaking or overtaken (abaft the beam,
    112.5-247.5 deg, and the faster ship astern, Rule 13), give-way (the target on the starboard
    side forward of the beam, Rule 15), else stand-on (Rule 17).

    Parameters
    ----------
    p_own, p_tgt : array_like
        Positions (m, x north, y east).
    psi_own, psi_tgt : float
        Headings (rad, clockwise from north).
    speed_own, speed_tgt : float
        Speeds (m/s).

    Returns
    -------
    str
        One of :data:`HEAD_ON`, :data:`OVERTAKING`, :data:`OVERTAKEN`, :data:`GIVE_WAY`, :data:`STAND_ON`.
    """
    beta = relative_bearing(p_own, psi_own, p_tgt)
    alpha = relative_bearing(p_tgt, psi_tgt, p_own)
    fold = lambda a: min(a, 360.0 - a)  # noqa: E731
    if fold(beta) <= 22.5 and fold(alpha) <= 22.5:
        return HEAD_ON
    if 112.5 <= alpha <= 247.5 and speed_own > speed_tgt:
        return OVERTAKING
    if 112.5 <= beta <= 247.5 and speed_tgt > speed_own:
        return OVERTAKEN
    if 0.0 < beta < 112.5:
        return GIVE_WAY
    return STAND_ON


def starboard_tangent(p_own, p_tgt, radius):
    """Right tangent point from the own ship to the circle around the target.

    Parameters
    ----------
    p_own, p_tgt : array_like
        Positions (m, x north, y east).
    radius : float
        The safety radius around the target (m).

    Returns
    -------
    numpy.ndarray
        The tangent point (2,) (m); inside the circle, a point ``radius`` abeam to starboard.
    """
    p_own, p_tgt = np.asarray(p_own, float), np.asarray(p_tgt, float)
    D = float(np.linalg.norm(p_tgt - p_own))
    theta = _bearing(p_own, p_tgt)
    if D <= radius:  # already inside: step out abeam to starboard
        return p_own + radius * np.array([np.cos(theta + np.pi / 2), np.sin(theta + np.pi / 2)])
    a = np.arcsin(radius / D)
    L = np.sqrt(D * D - radius * radius)
    return p_own + L * np.array([np.cos(theta + a), np.sin(theta + a)])


@dataclass(frozen=True)
class AvoidanceParams:
    """Risk trigger, tangent waypoint and return of the COLREGs avoidance (paper Table 5, ours), SI."""

    radius_m: float  # own-ship safety radius d_A
    target_radius_m: float  # d_B
    safety_boundary_m: float  # S_b
    tangent_margin_m: float
    d_cpa_m: float
    t_cpa_s: float
    stand_on_act_s: float  # stand-on / being overtaken: act when the clearance circle is this close in time
    d_th_m: float
    tangent_reached_m: float
    return_requires_diverging: bool
    return_clear_range_m: float
    return_checks_course: bool
    layer_starts_avoidance: bool  # the last-resort layer taking over on the path starts avoidance of that target
    goal_reached_m: float
    starboard_only_avoidance: bool

    @property
    def clearance(self) -> float:
        """r_own + r_target + S_b: the separation a pair must keep."""
        return self.radius_m + self.target_radius_m + self.safety_boundary_m
