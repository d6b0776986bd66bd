"""A stochastic UAS operator (pilot) model after MIT LL's DEGAS ``HeuristicOperatorModelR6``.

Timing.  An alert at or above the trigger level starts a response: the pilot acts after

    initial delay    t_i = t_i,min + Exp(mean t_i,mu)
  + coordination     t_c = t_c,min + Gamma(k, theta)      (alert levels below ``coordination_below``)
  + execution        t_e = t_e,min + Exp(mean t_e,mu)

provided the alert is still on then (an alert that clears before it is not flown).  While alerted
it re-evaluates every ``u_min[level] + Exp(u_mean[level])`` s (per level: none, proximate,
preventive, corrective, warning, violation).  Defaults and their values in deterministic mode are
R6's (``conf/solver/pilot_degas*.yaml``): 5 + 3 = 8 s without coordination, 5 + 11 + 3 = 19 s with.

Manoeuvre (``by_alert_level``, R6's ``HeuristicOperatorModelR6_ExternalFunctions``).  On each side of
the track (left, right; within 135 deg) the smallest turn that reaches the lowest alert level that side
offers, and on each side of the vertical speed (down, up) the smallest change that does, each with that
level (:func:`minimum_deviations`, ``getMinimumTurns``).  Between the two sides
(:func:`choose_minimum`, ``chooseMinimumManeuver``): when both are below the corrective level or at one
level, the smaller deviation with probability ``p_follow_min`` (always when the two differ by more
than ``max_relative_turn``; 1e6 for the vertical, as the Simulink block passes), else the larger one;
otherwise the side of the lower level; ties by ``prob_left_turn`` / ``prob_descend``.  Between the turn
and the vertical change (``chooseBetweenHorzAndVert``): the turn when it is preferred and at a level no
worse than the vertical one's, or not preferred but at a strictly better level.  A turn is preferred
with probability ``prob_turn[row, col]``, indexed as R6's Simulink model indexes it
(``uas_pilot_model_r6.slx``: two flat 1-D lookups feeding a selector, not the alert level the ``.m``
comments suggest): the row by the ownship's maximum vertical rate (breakpoints -1, 0 + 1e-6,
1000 + 1e-6 ft/min), the column by its maximum turn rate (-1, 0 + 1e-6, 2 + 1e-6 deg/s) -- 0.4 for an
ownship that turns 3 deg/s and climbs above 1000 ft/min, 0.65 at or below (:func:`turn_preference`).
The turn is enlarged by ``Gamma(k, theta) + offset`` (never reversed), with ``turn_gamma_alt`` when it
does not follow the minimum; the vertical change is flown ``vs_margin`` beyond its edge (assumption:
R6 flies altitude targets).  ``by_alert_level=False`` is the earlier choice: only the conflict-free
band edges, a turn when preferred or when only it is offered.  The flights are
``models.air.safety.flights``.

:class:`PilotModel` is the simpler fixed-delay pilot (``solver=pilot_bands``): a band edge flown
``delay`` seconds after the first alert at its level.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models import units as u


@dataclass(frozen=True)
class OperatorModel:
    """SI parameters (s, rad, m/s)."""

    level: int  # trigger: alert level (1 preventive, 2 corrective, 3 warning) that calls for a response
    coordination_below: int  # alerts below this level are coordinated with ATC before the manoeuvre
    initial_delay: tuple  # (min, exponential mean)
    coordination_delay: tuple  # (min, gamma k, gamma theta)
    execution_delay: tuple  # (min, exponential mean)
    update_min: tuple  # per alert state: none, proximate, preventive, corrective, warning, violation
    update_mean: tuple
    p_follow_min: float
    max_relative_turn: float  # rad
    prob_turn: np.ndarray  # (3, 3): rows by the ownship's maximum vertical rate, columns by its maximum turn rate
    turn_gamma: tuple  # (k, theta in rad, offset in rad)
    turn_gamma_alt: tuple  # the same for a turn that does not follow the minimum deviation
    prob_left_turn: float  # a turn left when the two sides give no choice
    prob_descend: float  # a descent when the two vertical options give no choice
    by_alert_level: bool  # True: R6's choice by each option's alert level; False: the conflict-free edges only
    vs_margin: float  # m/s beyond a vertical-speed band's edge
    dimensions: tuple  # band dimensions the pilot may fly: "hdir", "vs"
    clear_s: float  # below the trigger this long (and the return itself clear) before the return
    responds: bool  # False: an ownship without DAA (its alerts recorded, never flown): TCAS-only systems
    alert_filter: object = None  # models.air.safety.alert_filter.AlertFilter: what the pilot sees; None: the raw alert


def _gamma(rng, k, theta, n):
    return rng.gamma(k, theta, n) if k > 0 and theta > 0 else np.zeros(n)


def _exp(rng, mean, n):
    return rng.exponential(mean, n) if mean > 0 else np.zeros(n)


def response_delay(op: OperatorModel, alert_level: np.ndarray, rng) -> np.ndarray:
    """Seconds from the alert to the manoeuvre, one per alert (levels as DAIDALUS numbers them).

    Parameters
    ----------
    op : OperatorModel
        The delays' distributions.
    alert_level : numpy.ndarray
        int per alert: the level that started the response.
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    numpy.ndarray
        Initial + coordination (levels below ``coordination_below``) + execution delay (s).
    """
    n = len(alert_level)
    t = op.initial_delay[0] + _exp(rng, op.initial_delay[1], n)
    coord = op.coordination_delay[0] + _gamma(rng, op.coordination_delay[1], op.coordination_delay[2], n)
    t = t + np.where(alert_level < op.coordination_below, coord, 0.0)
    return t + op.execution_delay[0] + _exp(rng, op.execution_delay[1], n)


def update_interval(op: OperatorModel, alert_level: np.ndarray, violation: np.ndarray, rng) -> np.ndarray:
    """Seconds to the next re-evaluation, per alert (index: level + 1, proximate having no DAIDALUS
    level; a violation: the last entry).

    Parameters
    ----------
    op : OperatorModel
        The update intervals per alert state (minimum and exponential mean).
    alert_level : numpy.ndarray
        int per alert: the current level.
    violation : numpy.ndarray
        bool per alert: the corrective volume violated now.
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    numpy.ndarray
        The seconds to the next re-evaluation.
    """
    idx = np.where(violation, len(op.update_min) - 1, np.clip(alert_level, 0, 3) + np.where(alert_level > 0, 1, 0))
    mins, means = np.asarray(op.update_min, float)[idx], np.asarray(op.update_mean, float)[idx]
    return mins + np.where(means > 0, rng.exponential(np.where(means > 0, means, 1.0)), 0.0)


def wrap(a):
    """An angle folded into [-pi, pi).

    Parameters
    ----------
    a : float or numpy.ndarray
        An angle (rad).

    Returns
    -------
    float or numpy.ndarray
        ``a`` plus a multiple of 2 pi in [-pi, pi) (rad).
    """
    return (a + np.pi) % (2 * np.pi) - np.pi


VERTICAL_RATE_BREAKPOINTS_FPM = (-1.0, 0.0 + 1e-6, 1000.0 + 1e-6)  # uas_pilot_model_r6.slx, "1-D Lookup Table1"
TURN_RATE_BREAKPOINTS_DEG_S = (-1.0, 0.0 + 1e-6, 2.0 + 1e-6)  # uas_pilot_model_r6.slx, "1-D Lookup Table"


def _flat_index(breakpoints, x: float) -> int:
    """Simulink's flat 1-D lookup of the table (1, 2, 3), 0-based: the last breakpoint at or below x."""
    return int(np.clip(np.searchsorted(breakpoints, x, side="right") - 1, 0, len(breakpoints) - 1))


def turn_preference(op: OperatorModel, max_turn_rate: float, max_vertical_rate: float) -> float:
    """R6's probability of preferring a turn, from the ownship's maximum rates.

    Parameters
    ----------
    op : OperatorModel
        Its ``prob_turn`` table.
    max_turn_rate : float
        The ownship's maximum turn rate (rad/s); its magnitude is looked up, as R6 takes ``Abs``.
    max_vertical_rate : float
        The ownship's maximum vertical rate (m/s).

    Returns
    -------
    float
        ``prob_turn[row, col]``: the row by |max vertical rate| in ft/min against
        :data:`VERTICAL_RATE_BREAKPOINTS_FPM`, the column by |max turn rate| in deg/s against
        :data:`TURN_RATE_BREAKPOINTS_DEG_S` (flat lookups, as the Simulink model's).
    """
    row = _flat_index(VERTICAL_RATE_BREAKPOINTS_FPM, abs(max_vertical_rate) / u.FPM)
    col = _flat_index(TURN_RATE_BREAKPOINTS_DEG_S, float(np.degrees(abs(max_turn_rate))))
    return float(op.prob_turn[row, col])


# the alert level an option's band stands for (R6 reads DAIDALUS' band values 0 none .. 3 near);
# RECOVERY, where the guidance points when every direction is in conflict, counts as preventive
# (assumption: below the corrective level that R6's choice weighs)
REGION_LEVEL = {"NONE": 0, "FAR": 1, "MID": 2, "NEAR": 3, "RECOVERY": 1}
# getMinimumTurns reads 271 one-degree track bands: -135 to +135 deg from the current track
R6_TURN_SPAN = np.radians(135.0)


def minimum_deviations(b, own: float, span: float, step: float, circular: bool) -> tuple[np.ndarray, np.ndarray]:
    """R6's ``getMinimumTurns`` on one band dimension: on each side (below, above ``own``) the
    smallest deviation that reaches the lowest alert level the side offers, and that level.

    Parameters
    ----------
    b : DimensionBands
        The dimension's coloured intervals ``(low, up, region)`` (SI).
    own : float
        The ownship's value now (rad or m/s).
    span : float
        The largest deviation looked at on each side.
    step : float
        The spacing of the deviations looked at (R6: 1 deg of track).
    circular : bool
        True for track angles (values taken modulo 2 pi).

    Returns
    -------
    tuple of numpy.ndarray
        Deviations (2,) (below: <= 0, above: >= 0) and their levels (2,) (``REGION_LEVEL``; inf where
        the side offers no value inside the bands).
    """
    lows = np.array([iv[0] for iv in b.intervals], float)
    ups = np.array([iv[1] for iv in b.intervals], float)
    levels = np.array([REGION_LEVEL[iv[2]] for iv in b.intervals], float)
    devs = np.arange(0.0, span + step / 2, step)
    out_dev, out_level = np.zeros(2), np.full(2, np.inf)
    for side, sign in enumerate((-1.0, 1.0)):
        x = own + sign * devs
        if circular:
            x = np.mod(x, 2 * np.pi)
        inside = (x[:, None] >= lows[None, :] - 1e-9) & (x[:, None] <= ups[None, :] + 1e-9)
        lv = np.where(inside, levels[None, :], np.inf).min(axis=1)
        if np.isfinite(lv).any():
            k = int(np.argmin(lv))  # the first (smallest) deviation at the lowest level
            out_dev[side], out_level[side] = sign * devs[k], lv[k]
    return out_dev, out_level


def choose_minimum(options, levels, p_min: float, p_first: float, max_diff: float, rng) -> tuple[int, bool]:
    """R6's ``chooseMinimumManeuver``: the option (0 or 1) of two and whether it follows the minimum.

    Below the corrective level on both sides (or at equal levels) the smaller deviation is taken with
    probability ``p_min`` (always when the two differ by more than ``max_diff``), else the larger one
    (not following); otherwise the side of the lower level.  With nothing to tell them apart, the
    first with probability ``p_first``.

    Parameters
    ----------
    options, levels : sequence of float
        The two deviations (signed) and their alert levels.
    p_min, p_first : float
        Probabilities of the smaller deviation and of the first option.
    max_diff : float
        Difference of the magnitudes beyond which the smaller one is always taken.
    rng : numpy.random.Generator
        The random stream (two draws, as R6 makes them).

    Returns
    -------
    tuple
        (index 0 or 1, follows the minimum).
    """
    mags = np.abs(np.asarray(options, float))
    lv = np.asarray(levels, float)
    prefer_min = rng.random() < p_min or abs(mags[1] - mags[0]) > max_diff
    first = rng.random() < p_first
    if (lv < 2).all() or lv[0] == lv[1]:
        if mags[0] != mags[1]:
            small = int(np.argmin(mags))
            return (small, True) if prefer_min else (1 - small, False)
    elif lv[0] != lv[1]:
        return int(np.argmin(lv)), True
    return (0 if first else 1), True


def _choose_by_level(op: OperatorModel, track: float, vs: float, p_turn: float, bands: dict, rng):
    """R6's choice (``getMinimumTurns``, ``chooseMinimumManeuver``, ``chooseBetweenHorzAndVert``):
    (turn or not, the chosen deviation, follows the minimum), or None without any option."""
    turn = vert = None
    if "hdir" in bands:
        devs, lv = minimum_deviations(bands["hdir"], track, R6_TURN_SPAN, np.radians(1.0), True)
        if np.isfinite(lv).any():
            i, follows = choose_minimum(devs, lv, op.p_follow_min, op.prob_left_turn, op.max_relative_turn, rng)
            turn = (float(devs[i]), float(lv[i]), follows)
    if "vs" in bands:
        b = bands["vs"]
        span = max(abs(b.intervals[0][0] - vs), abs(b.intervals[-1][1] - vs)) if b.intervals else 0.0
        devs, lv = minimum_deviations(b, vs, span, 100 * u.FPM / 4, False)
        if np.isfinite(lv).any():
            devs = devs + np.sign(devs) * op.vs_margin
            i, _ = choose_minimum(devs, lv, op.p_follow_min, op.prob_descend, 1e6, rng)
            vert = (float(devs[i]), float(lv[i]))
    if turn is None and vert is None:
        return None
    prefer_turn = rng.random() < p_turn
    if turn is None or vert is None:
        pick_turn = vert is None
    else:
        pick_turn = turn[1] <= vert[1] if prefer_turn else turn[1] < vert[1]
    chosen = (True, turn[0], turn[2]) if pick_turn else (False, vert[0], True)
    return None if chosen[1] == 0 else chosen  # already at the lowest level: nothing to fly


def _choose_by_edges(op: OperatorModel, track: float, vs: float, p_turn: float, bands: dict, rng):
    """The conflict-free band edges only (each dimension's resolutions), a turn when preferred or
    when only it is offered: (turn or not, the chosen deviation, follows the minimum), or None."""
    turns = []
    if "hdir" in bands:
        b = bands["hdir"]
        for res in (b.resolution_low, b.resolution_up):
            if np.isfinite(res):
                turns.append(float(wrap(res - track)))
    climbs = []
    if "vs" in bands:
        b = bands["vs"]
        for res, side in ((b.resolution_low, -1.0), (b.resolution_up, 1.0)):
            if np.isfinite(res):
                climbs.append(float(res) + side * op.vs_margin - vs)
    if not turns and not climbs:
        return None
    prefer_turn = rng.random() < p_turn
    turn = bool(turns) and (prefer_turn or not climbs)
    options = turns if turn else climbs
    follows = True
    if len(options) == 2 and abs(abs(options[0]) - abs(options[1])) > 0:
        small = int(np.argmin(np.abs(options)))
        prefer_min = rng.random() < op.p_follow_min or (
            turn and abs(abs(options[0]) - abs(options[1])) > op.max_relative_turn
        )
        pick, follows = (options[small], True) if prefer_min else (options[1 - small], False)
    else:
        pick = options[0] if len(options) == 1 or rng.random() < 0.5 else options[1]
    return turn, pick, follows


def choose(op: OperatorModel, track: float, vs: float, p_turn: float, bands: dict, rng) -> tuple[str, float] | None:
    """The manoeuvre at one alert: ("hdir", target track in rad) or ("vs", target vertical speed in
    m/s), or None when no dimension offers a resolution.  ``bands``: dimension -> DimensionBands;
    ``p_turn``: the probability of preferring a turn (:func:`turn_preference`).

    Parameters
    ----------
    op : OperatorModel
        The pilot's choice parameters.
    track, vs : float
        The ownship's track (rad) and vertical speed (m/s) now.
    p_turn : float
        The probability of preferring a turn.
    bands : dict
        Band dimension (``hdir``, ``vs``) -> its DimensionBands (resolutions on each side).
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    tuple or None
        (``"hdir"``, target track rad) or (``"vs"``, target vertical speed m/s); None without any
        resolution.
    """
    chosen = (_choose_by_level if op.by_alert_level else _choose_by_edges)(op, track, vs, p_turn, bands, rng)
    if chosen is None:
        return None
    turn, pick, follows = chosen
    if not turn:
        return "vs", vs + pick
    k, theta, offset = op.turn_gamma if follows else op.turn_gamma_alt
    extra = (rng.gamma(k, theta) if k > 0 and theta > 0 else 0.0) + offset
    size = pick + np.sign(pick) * extra
    if pick != 0 and np.sign(size) != np.sign(pick):
        size = pick
    return "hdir", float(np.mod(track + size, 2 * np.pi))


@dataclass(frozen=True)
class PilotModel:
    """The fixed-delay pilot of :func:`mitigated` (SI)."""

    delay: float  # s from the first alert at `level` to the start of the manoeuvre
    level: int  # alert level that calls for the manoeuvre (2: corrective)
    clear_s: float  # s below `level` before the return to the track
    dimension: str  # the band dimension flown: "hdir" (track) or "vs" (vertical speed)
    margin: float  # rad flown beyond a track band's edge, on the preferred side
    vs_margin: float  # m/s flown beyond a vertical-speed band's edge, on the preferred side
