"""Last time to manoeuvre of one pair in one kinematic band dimension, as one compiled search.

DAIDALUS ``last_time_to_maneuver`` (v2.0.4 ``DaidalusRealBands`` / ``DaidalusCore``,
re-derived): the latest time t from now at which starting a manoeuvre of the
dimension still avoids the corrective volume.  Both aircraft are projected to t at
constant velocity; t is *red* when the projected pair is in violation or, the
ownship value being valid, no candidate of the dimension (either side, kinematic
manoeuvre from t) is green against the intruder over [0, lookahead].  Bisection on
t in [0, time in] to 0.5 s: start red = time in, green = 0, pivot = 0; the result
is the last green pivot, -inf when no pivot was green.

The candidate tests are the band loops of :mod:`models.air.bands.loops` with the
same arguments the Python band search gives them (``los_step`` off, no recovery
volume), on the same compiled trajectories (:mod:`models.air.bands.maneuvers`), so the
result equals the candidate-by-candidate search bit for bit; what is compiled here
is the bisection around them, which a Python loop ran pivot by pivot.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from models.air.bands import kernels as bk
from models.air.bands import loops as bl
from models.air.bands import maneuvers

HDIR, HS, VS, ALT = 0, 1, 2, 3  # the dimension codes of :func:`last_time`
_BLOCK = 32  # altitude targets per block of the level-out search


@nb.njit(cache=True, error_model="numpy")
def _side_any(o, si, vi, p, T, rp, lookahead, dim, d, mx, step, rate):
    """Some candidate of one side (d = -1 left/down, +1 right/up; mx steps) is green."""
    ts = step / rate
    t = np.arange(mx + 1) * ts
    if dim == HDIR:
        pos, vel = maneuvers.turn(o, t, rate, d)
    elif dim == HS:
        pos, vel = maneuvers.gs_accel(o, t, rate, d)
    else:
        pos, vel = maneuvers.vs_accel(o, t, rate, d)
    sat = np.empty_like(pos)
    for k in range(mx + 1):
        for c in range(3):
            sat[k, c] = pos[k, c] - t[k] * vel[k, c]
    prior = np.ones(mx + 1, dtype=np.bool_)
    return bl.kinematic_side_all(bl.Side(sat, vel, t, ts), si, vi, _test(p, T, rp, lookahead), prior, np.int64(1)).any()


@nb.njit(cache=True)
def _test(p, T, rp, lookahead):
    """The band loops' test here: the corrective volume rows p over [0, T], no recovery volume, a
    violation at each manoeuvre sample (``los_step`` off)."""
    # typed values, not literals: numba compiles a callee once per literal it is passed
    no = np.bool_(False)
    return bl.GreenTest(np.int64(0), p, 0.0, T, np.int64(1), rp, no, lookahead, no)


@nb.njit(cache=True, error_model="numpy")
def _altitude_any(o, si, vi, p, T, rp, lookahead, tgt, rate, accel):
    """Some level-out target is green: the targets in blocks of ``_BLOCK`` from the lowest, each
    block's level-out samples built only when the blocks before it had no green target (a target's
    test does not depend on the others; a shared manoeuvre is copied within a block as within the
    whole grid, the same result)."""
    test = _test(p, T, rp, lookahead)
    for a in range(0, tgt.shape[0], _BLOCK):
        blk = tgt[a : a + _BLOCK]
        J = blk.shape[0]
        level_pos, level_vel = np.empty((J, 3)), np.empty((J, 3))
        for j in range(J):
            level_pos[j, 0], level_pos[j, 1], level_pos[j, 2] = o[0], o[1], blk[j]
            level_vel[j, 0], level_vel[j, 1], level_vel[j, 2] = o[3], o[4], 0.0
        times, ts, used, pos, vel, p1, v1, rep = maneuvers.alt_samples(o, blk, rate, accel, lookahead)
        t1c, t2c, t3c, _, _, ok = times
        prior = np.ones(J, dtype=np.bool_)
        lv = bl.LevelOut(ts, used, pos, vel, p1, v1, t1c, t2c, t3c, ok, rep, level_pos, level_vel)
        if bl.altitude_targets_all(lv, si, vi, test, prior, np.int64(1)).any():
            return True
    return False


@nb.njit(cache=True, error_model="numpy")
def last_time(own, intr, t_in, p, lookahead, dim, valid, maxl, maxr, step, rate, tgt, alt_lo, alt_hi, accel):
    """Last time to manoeuvre (s) of dimension ``dim`` (HDIR, HS, VS: ``maxl`` / ``maxr`` steps of
    ``step`` at ``rate``, ``valid`` the ownship value in range -- both fixed, the velocity does not
    change with t; ALT: level-outs to ``tgt`` at climb rate ``rate`` and acceleration ``accel``, the
    altitude valid in [alt_lo, alt_hi]).  ``p`` (1, ROW): the corrective volume's row
    (models.air.wellclear.sum); ``t_in`` > 0 the time the loss starts.  -inf when it is already too late.

    Parameters
    ----------
    own, intr : numpy.ndarray
        (6,) each: position (m) and velocity (m/s) now.
    t_in : float
        When the corrective volume's loss starts (s, > 0).
    p : numpy.ndarray
        (1, ROW) the corrective volume's row.
    lookahead : float
        The band lookahead (s).
    dim : int
        The dimension (HDIR, HS, VS, ALT).
    valid : bool
        The ownship's value is in the dimension's range (HDIR, HS, VS).
    maxl, maxr : int
        Candidate steps to the left / down and right / up (HDIR, HS, VS).
    step, rate : float
        The candidate step and the manoeuvre rate (SI: rad, m/s, m/s per step; rad/s, m/s^2; ALT: the climb rate in m/s).
    tgt : numpy.ndarray
        (J,) altitude targets (m; ALT).
    alt_lo, alt_hi : float
        The altitude range (m; ALT).
    accel : float
        The vertical acceleration (m/s^2; ALT).

    Returns
    -------
    float
        The last time (s) at which a manoeuvre of the dimension still keeps out of the volume; -inf
        when none does now.
    """
    # typed values, not literals: numba compiles a callee once per literal it is passed
    one = np.int64(1)
    no_rec = np.zeros((1, 2))
    T = np.full(1, lookahead)
    rp = no_rec
    o, si, vi = np.empty(6), np.empty((1, 3)), np.empty((1, 3))
    red_t, green_t, pivot = t_in, 0.0, 0.0
    while red_t - green_t > 0.5:
        for c in range(3):
            o[c], o[c + 3] = own[c] + pivot * own[c + 3], own[c + 3]
            si[0, c], vi[0, c] = intr[c] + pivot * intr[c + 3], intr[c + 3]
        red = bk.violation(
            o[0] - si[0, 0], o[1] - si[0, 1], o[2] - si[0, 2], o[3] - vi[0, 0], o[4] - vi[0, 1], o[5] - vi[0, 2], p[0]
        )
        ok = valid if dim != ALT else alt_lo - 1e-9 <= o[2] <= alt_hi + 1e-9
        if not red and ok:
            if dim == ALT:
                red = not _altitude_any(o, si, vi, p, T, rp, lookahead, tgt, rate, accel)
            else:
                red = not (
                    _side_any(o, si, vi, p, T, rp, lookahead, dim, -1, maxl, step, rate)
                    or _side_any(o, si, vi, p, T, rp, lookahead, dim, one, maxr, step, rate)
                )
        if red:
            red_t = pivot
        else:
            green_t = pivot
        pivot = 0.5 * (red_t + green_t)
    return -np.inf if green_t == 0.0 else green_t
