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
    altitude: object = None  # AltitudeManoeuvre: R6's altitude targets (the "alt" dimension)
    heading_bin: float = 0.0  # rad: targets rounded to this heading bin (R6: 5 deg; 0: not rounded)


@dataclass(frozen=True)
class AltitudeManoeuvre:
    """R6's vertical manoeuvre (SI): an altitude target beyond the minimum suggestion by
    ``Gamma(k, theta) + offset``, rounded to ``bin``, never below ``floor`` AGL, flown at ``rate``."""

    k: float  # altitudeK
    theta: float  # m, altitudeTheta
    offset: float  # m, altitudeOffset
    bin: float  # m: the altitude bins the target is rounded to (R6 5.0: 100 ft)
    floor: float  # m AGL: no target below it (R6 6.0: 500 ft)
    rate: float  # m/s: the vertical rate the target is flown at (desiredVertRate_ftpm)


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


# R6's band values (User's Guide V6, A.1 Guidance): 0 no conflict, 1 recovery, above 1 a conflict,
# increasing with severity (getMinimumTurns reads 0 to 4); UNKNOWN (outside the bands' range) is no option
REGION_LEVEL = {"NONE": 0, "RECOVERY": 1, "FAR": 2, "MID": 3, "NEAR": 4, "UNKNOWN": np.inf}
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


R6_ALT_STEP = 500 * u.FT  # the guidance's altitude pairs: 500 ft apart, 2 below the rounded altitude, 3 above
R6_ALT_FLOOR = 500 * u.FT  # getMinimumAltitudes: a pair at or below 500 ft is always a descent candidate


def altitude_guidance(b, h: float) -> tuple[np.ndarray, np.ndarray]:
    """R6's altitude guidance from altitude bands: six altitudes 500 ft apart around the rounded
    altitude (two below, one at it, three above) and the band value at each (inf outside the bands).

    Parameters
    ----------
    b : DimensionBands
        The altitude bands (m AGL, coloured intervals).
    h : float
        The ownship's altitude (m AGL).

    Returns
    -------
    tuple of numpy.ndarray
        Altitudes (6,) (m) and band values (6,) (``REGION_LEVEL``).
    """
    alts = np.round(h / R6_ALT_STEP) * R6_ALT_STEP + R6_ALT_STEP * np.arange(-2, 4)
    values = np.full(6, np.inf)
    for lo, up, region in b.intervals:
        inside = (alts >= lo - 1e-6) & (alts <= up + 1e-6)
        values = np.where(inside, np.minimum(values, REGION_LEVEL[region]), values)
    return alts, values


def minimum_altitudes(alts: np.ndarray, values: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """R6's ``getMinimumAltitudes``: the descent and climb altitudes (2,) that reach the lowest band value
    below and above the rounded altitude, and those values (2,), as the function computes them (a
    pair at or below 500 ft always taken as the descent; a target next to a worse band held at the
    rounded altitude; both at the current altitude when they tie).

    Parameters
    ----------
    alts, values : numpy.ndarray
        The six guidance pairs (:func:`altitude_guidance`), in increasing altitude.
    h : float
        The ownship's altitude (m AGL).

    Returns
    -------
    tuple of numpy.ndarray
        (descent, climb) altitudes (m) and their band values.
    """
    rounded = float(np.round(h / R6_ALT_STEP) * R6_ALT_STEP)
    best_down = best_up = 5.0
    i_down = i_up = 0
    for i in range(len(alts)):
        if alts[i] <= rounded + 1e-6 and (values[i] <= best_down or alts[i] <= R6_ALT_FLOOR + 1e-6):
            best_down, i_down = values[i], i
        if alts[i] >= rounded - 1e-6 and values[i] < best_up:
            best_up, i_up = values[i], i
    out = np.array([alts[i_down], alts[i_up]], float)
    flags = np.array([values[i_down], values[i_up]], float)
    if i_down > 0 and values[i_down - 1] > values[i_down]:
        out[0] = rounded
    if i_up < len(alts) - 1 and values[i_up + 1] > values[i_up]:
        out[1] = rounded
    if out[0] == out[1] and flags[0] == flags[1]:
        out[:] = h
    else:
        out[0], out[1] = min(out[0], h), max(out[1], h)
    return out, flags


def _altitude_option(op: OperatorModel, h: float, vs: float, b, rng):
    """R6's vertical choice on altitude bands: (change of altitude, its band value), or None."""
    alts, values = altitude_guidance(b, h)
    if not np.isfinite(values).any():
        return None
    targets, flags = minimum_altitudes(alts, values, h)
    i, _ = choose_minimum(targets - h, flags, op.p_follow_min, op.prob_descend, 1e6, rng)
    return None if not np.isfinite(flags[i]) else (float(targets[i] - h), float(flags[i]))


def altitude_target(a: AltitudeManoeuvre, h: float, vs: float, change: float, rng) -> float:
    """The altitude R6 flies to for a chosen change (``drawManeuverMagnitude`` with the altitude
    parameters, never reversed; rounded to ``a.bin`` unless it holds a level altitude; not below
    ``a.floor``).

    Parameters
    ----------
    a : AltitudeManoeuvre
        The magnitude, rounding and floor.
    h, vs : float
        The ownship's altitude (m AGL) and vertical speed (m/s).
    change : float
        The chosen minimum change (m, signed; 0: hold).
    rng : numpy.random.Generator
        The magnitude's random stream.

    Returns
    -------
    float
        The target altitude (m AGL).
    """
    extra = (rng.gamma(a.k, a.theta) if a.k > 0 and a.theta > 0 else 0.0) + a.offset
    size = change + np.sign(change) * extra
    if change != 0 and np.sign(size) != np.sign(change):
        size = change
    target = h + size
    if a.bin > 0 and not (size == 0 and vs == 0):
        target = float(np.round(target / a.bin) * a.bin)
    return max(target, a.floor)


def _choose_by_level(op: OperatorModel, track: float, vs: float, p_turn: float, bands: dict, rng, h: float = 0.0):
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
    elif "alt" in bands:
        vert = _altitude_option(op, h, vs, bands["alt"], rng)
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


def choose(
    op: OperatorModel, track: float, vs: float, p_turn: float, bands: dict, rng, h: float = 0.0
) -> tuple[str, float] | None:
    """The manoeuvre at one alert: ("hdir", target track in rad), ("vs", target vertical speed in
    m/s) or ("alt", target altitude in m AGL), or None when no dimension offers a resolution.
    ``bands``: dimension -> DimensionBands; ``p_turn``: the probability of preferring a turn
    (:func:`turn_preference`); ``h``: the ownship's altitude (the "alt" dimension).

    Parameters
    ----------
    op : OperatorModel
        The pilot's choice parameters.
    track, vs : float
        The ownship's track (rad) and vertical speed (m/s) now.
    p_turn : float
        The probability of preferring a turn.
    bands : dict
        Band dimension (``hdir``, ``vs``, ``alt``) -> its DimensionBands.
    rng : numpy.random.Generator
        The random stream.
    h : float
        The ownship's altitude (m AGL).

    Returns
    -------
    tuple or None
        (``"hdir"``, target track rad), (``"vs"``, target vertical speed m/s) or (``"alt"``, target
        altitude m AGL); None without any resolution.
    """
    if op.by_alert_level:
        chosen = _choose_by_level(op, track, vs, p_turn, bands, rng, h)
    else:
        chosen = _choose_by_edges(op, track, vs, p_turn, bands, rng)
    if chosen is None:
        return None
    turn, pick, follows = chosen
    if not turn:
        if "alt" in bands:
            return "alt", altitude_target(op.altitude, h, vs, pick, rng)
        return "vs", vs + pick
    k, theta, offset = op.turn_gamma if follows else op.turn_gamma_alt
    extra = (rng.gamma(k, theta) if k > 0 and theta > 0 else 0.0) + offset
    size = pick + np.sign(pick) * extra
    if pick != 0 and np.sign(size) != np.sign(pick):
        size = pick
    target = track + size
    if op.heading_bin > 0:  # R6 5.0: horizontal manoeuvres in 5 deg heading bins
        target = np.round(target / op.heading_bin) * op.heading_bin
    return "hdir", float(np.mod(target, 2 * np.pi))


@dataclass(frozen=True)
class PilotModel:
    """The fixed-delay pilot of :func:`mitigated` (SI)."""

    delay: float  # s from the first alert at `level` to the start of the manoeuvre
    level: int  # alert level that calls for the manoeuvre (2: corrective)
    clear_s: float  # s below `level` before the return to the track
    dimension: str  # the band dimension flown: "hdir" (track) or "vs" (vertical speed)
    margin: float  # rad flown beyond a track band's edge, on the preferred side
    vs_margin: float  # m/s flown beyond a vertical-speed band's edge, on the preferred side
