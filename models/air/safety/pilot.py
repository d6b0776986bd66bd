"""A stochastic UAS operator (pilot) model after MIT LL's DEGAS ``HeuristicOperatorModelR6``.

Timing.  An alert at or above the trigger level starts a response: the pilot acts after

    initial delay    t_i = t_i,min + Exp(mean t_i,mu)
  + coordination     t_c = t_c,min + Gamma(k, theta)      (alert levels below ``coordination_below``)
  + execution        t_e = t_e,min + Exp(mean t_e,mu)

provided the alert is still on then (an alert that clears before it is not flown).  While alerted
it re-evaluates every ``u_min[level] + Exp(u_mean[level])`` s (per level: none, proximate,
preventive, corrective, warning, violation).  Defaults and their values in deterministic mode are
R6's (``conf/solver/pilot_degas*.yaml``): 5 + 3 = 8 s without coordination, 5 + 11 + 3 = 19 s with.

Manoeuvre.  From the guidance bands at the time it acts: the smallest turn to the left and to the
right that leaves the conflict bands, the one with the smaller deviation taken with probability
``p_follow_min`` (always when the two differ by more than ``max_relative_turn``), enlarged by
``Gamma(k_turn, theta_turn) + offset_turn`` (never reversed); or a vertical-speed resolution on the
side of the smaller change.  A turn is preferred with probability ``prob_turn[row, col]``, indexed as
R6's Simulink model indexes it (``uas_pilot_model_r6.slx``: two flat 1-D lookups feeding a selector,
not the alert level the ``.m`` comments suggest): the row by the ownship's maximum vertical rate
(breakpoints -1, 0 + 1e-6, 1000 + 1e-6 ft/min), the column by its maximum turn rate (-1, 0 + 1e-6,
2 + 1e-6 deg/s) -- 0.4 for an ownship that turns 3 deg/s and climbs above 1000 ft/min, 0.65 at or
below (:func:`turn_preference`).  The turn is taken when preferred, or when only it is available.  The flights are ``models.air.safety.flights``.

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
    vs_margin: float  # m/s beyond a vertical-speed band's edge
    dimensions: tuple  # band dimensions the pilot may fly: "hdir", "vs"
    clear_s: float  # below the trigger this long (and the return itself clear) before the return
    responds: bool  # False: an ownship without DAA (its alerts recorded, never flown): TCAS-only systems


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
    if len(options) == 2 and abs(abs(options[0]) - abs(options[1])) > 0:
        small = int(np.argmin(np.abs(options)))
        prefer_min = rng.random() < op.p_follow_min or (
            turn and abs(abs(options[0]) - abs(options[1])) > op.max_relative_turn
        )
        pick = options[small if prefer_min else 1 - small]
    else:
        pick = options[0] if len(options) == 1 or rng.random() < 0.5 else options[1]
    if not turn:
        return "vs", vs + pick
    k, theta, offset = op.turn_gamma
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
