"""Whole green-mask loops of the band search, compiled (numba): one call tests every candidate of a
manoeuvre side (kinematic or instantaneous) or every level-out target against every intruder.

The loops take three bundles (named tuples, so the compiled signatures stay short and read the same
in Python and in compiled callers):

* :class:`GreenTest` -- what makes a candidate red: the conflict volume (``kind`` 0 = DWC rows
  :data:`models.air.wellclear.sum.ROW` per intruder, 1 = cylinder (D, H)) over [max(B, t_k), T_n + t_k]
  and, with ``has_rec``, the recovery volume (``rkind``, ``rp``) over [t_k, B]; ``lookahead`` clips
  every window, ``step`` tests the manoeuvre path per sample as DAIDALUS' bands do
  (:func:`models.air.bands.kernels.loss_on_step`);
* :class:`Side` -- a kinematic side's samples: candidate k is flown for ``t[k]``, then projected
  linearly from (``sat[k]`` back-projected to t = 0, ``vel[k]``); ``ts`` the time between samples;
* :class:`LevelOut` -- the level-out samples of the altitude targets
  (:func:`models.air.bands.maneuvers.alt_samples`) and the level states ``lpos``, ``lvel``.

Each loop has two forms: per intruder (green (N, K) and whether any candidate is red (N,)), and
``*_all``: ``prior & green.all(axis=0)`` testing a candidate only until its first red intruder,
``run`` > 0 ending once that many consecutive candidates are green.
"""

from __future__ import annotations

from collections import namedtuple

import numba as nb
import numpy as np

from models.air.bands.kernels import det_cd, loss_on_step

GreenTest = namedtuple("GreenTest", "kind p B T rkind rp has_rec lookahead step")
Side = namedtuple("Side", "sat vel t ts")
LevelOut = namedtuple("LevelOut", "ts used pos vel p1 v1 t1 t2 t3 ok rep lpos lvel")


@nb.njit(cache=True, inline="always")
def _red_from(test, n, sx, sy, sz, vx, vy, vz, T, tsk):
    """Negation of DAIDALUS no_CD_future_traj from manoeuvre time tsk: the conflict volume over
    [max(B, tsk), T] or, with a recovery volume, that one over [tsk, B]."""
    if det_cd(test.kind, test.p, n, sx, sy, sz, vx, vy, vz, test.B, T, tsk, test.lookahead):
        return True
    return test.has_rec and det_cd(test.rkind, test.rp, n, sx, sy, sz, vx, vy, vz, 0.0, test.B, tsk, test.lookahead)


# --------------------------------------------------------------------------
# kinematic sides


@nb.njit(cache=True, inline="always")
def _kin_first_los(n, side, si, vi, test):
    """First sample of a kinematic side with a loss on the manoeuvre path (K: none)."""
    sat, vel, t = side.sat, side.vel, side.t
    K = t.shape[0]
    for k in range(K):
        tk = t[k]
        if tk >= test.lookahead:
            break
        sx, sy, sz = sat[k, 0] - si[n, 0], sat[k, 1] - si[n, 1], sat[k, 2] - si[n, 2]
        vx, vy, vz = vel[k, 0] - vi[n, 0], vel[k, 1] - vi[n, 1], vel[k, 2] - vi[n, 2]
        # a loss on the path over the step (the conflict volume from B on, the recovery volume up to B);
        # tested here, not in a helper: a call per sample doubles the loop's time
        if tk >= test.B and loss_on_step(test.kind, test.p, n, sx, sy, sz, vx, vy, vz, tk, tk + side.ts, test.step):
            return k
        if (
            test.has_rec
            and tk <= test.B
            and loss_on_step(test.rkind, test.rp, n, sx, sy, sz, vx, vy, vz, tk, min(tk + side.ts, test.B), test.step)
        ):
            return k
    return K


@nb.njit(cache=True, inline="always")
def _kin_red(n, k, side, si, vi, test):
    """Candidate k of a kinematic side is red for intruder n from its manoeuvre point on."""
    sat, vel, tk = side.sat, side.vel, side.t[k]
    sx, sy, sz = sat[k, 0] - si[n, 0], sat[k, 1] - si[n, 1], sat[k, 2] - si[n, 2]
    vx, vy, vz = vel[k, 0] - vi[n, 0], vel[k, 1] - vi[n, 1], vel[k, 2] - vi[n, 2]
    return _red_from(test, n, sx, sy, sz, vx, vy, vz, test.T[n] + tk, tk)


@nb.njit(cache=True)
def kinematic_side(side, si, vi, test):
    """Green candidates (N, K) of one manoeuvre side and whether any candidate is red (N,); a loss
    on the path itself at any sample up to k closes the rest of the side.

    Parameters
    ----------
    side : Side
        The side's K samples (module docstring).
    si, vi : numpy.ndarray
        The intruders' positions (m) and velocities (m/s) at t = 0, (N, 3).
    test : GreenTest
        What makes a candidate red (module docstring).

    Returns
    -------
    green : numpy.ndarray
        (N, K) bool: candidate k is green for intruder n.
    red_any : numpy.ndarray
        (N,) bool: some candidate is red for intruder n.
    """
    K, N = side.t.shape[0], si.shape[0]
    green = np.zeros((N, K), dtype=np.bool_)
    red_any = np.zeros(N, dtype=np.bool_)
    for n in range(N):
        first_los = _kin_first_los(n, side, si, vi, test)
        for k in range(K):
            red = _kin_red(n, k, side, si, vi, test)
            red_any[n] |= red
            green[n, k] = k < first_los and not red
    return green, red_any


@nb.njit(cache=True)
def kinematic_side_all(side, si, vi, test, prior, run):
    """Candidates (K,) green for every intruder and in ``prior`` (K,) (module docstring).

    Parameters
    ----------
    side : Side
        The side's K samples.
    si, vi : numpy.ndarray
        The intruders' positions (m) and velocities (m/s), (N, 3).
    test : GreenTest
        What makes a candidate red (module docstring).
    prior : numpy.ndarray
        (K,) bool: the candidates still in play.
    run : int
        Stop once this many consecutive candidates are green (0: test them all).

    Returns
    -------
    numpy.ndarray
        (K,) bool: green for every intruder and in ``prior`` (beyond an early stop: False).
    """
    K, N = side.t.shape[0], si.shape[0]
    first = K
    for n in range(N):
        first = min(first, _kin_first_los(n, side, si, vi, test))
    green = np.zeros(K, dtype=np.bool_)
    count = 0
    for k in range(first):
        ok = prior[k]
        if ok:
            for n in range(N):
                if _kin_red(n, k, side, si, vi, test):
                    ok = False
                    break
        green[k] = ok
        count = count + 1 if ok else 0
        if run and count >= run:
            break
    return green


# --------------------------------------------------------------------------
# instantaneous velocity changes


@nb.njit(cache=True, inline="always")
def _inst_red(n, k, pos, vel, si, vi, test):
    sx, sy, sz = pos[k, 0] - si[n, 0], pos[k, 1] - si[n, 1], pos[k, 2] - si[n, 2]
    vx, vy, vz = vel[k, 0] - vi[n, 0], vel[k, 1] - vi[n, 1], vel[k, 2] - vi[n, 2]
    return _red_from(test, n, sx, sy, sz, vx, vy, vz, test.T[n], 0.0)


@nb.njit(cache=True)
def instant_side(pos, vel, si, vi, test):
    """Green candidates (N, K) of instantaneous velocity changes vel[k] from pos (K, 3).

    Parameters
    ----------
    pos, vel : numpy.ndarray
        The ownship's position (m) and each candidate velocity (m/s), (K, 3).
    si, vi, test
        As :func:`kinematic_side`.

    Returns
    -------
    green : numpy.ndarray
        (N, K) bool.
    red_any : numpy.ndarray
        (N,) bool: some candidate is red for intruder n.
    """
    K, N = vel.shape[0], si.shape[0]
    green = np.zeros((N, K), dtype=np.bool_)
    red_any = np.zeros(N, dtype=np.bool_)
    for n in range(N):
        for k in range(K):
            red = _inst_red(n, k, pos, vel, si, vi, test)
            red_any[n] |= red
            green[n, k] = not red
    return green, red_any


@nb.njit(cache=True)
def instant_side_all(pos, vel, si, vi, test, prior, run):
    """``prior & instant_side(...)[0].all(axis=0)`` with the early exits of ``kinematic_side_all``.

    Parameters
    ----------
    pos, vel : numpy.ndarray
        The ownship's position (m) and each candidate velocity (m/s), (K, 3).
    si, vi, test, prior, run
        As :func:`kinematic_side_all` (``prior`` and the result over this loop's candidates).

    Returns
    -------
    numpy.ndarray
        (K,) bool.
    """
    K, N = vel.shape[0], si.shape[0]
    green = np.zeros(K, dtype=np.bool_)
    count = 0
    for k in range(K):
        ok = prior[k]
        if ok:
            for n in range(N):
                if _inst_red(n, k, pos, vel, si, vi, test):
                    ok = False
                    break
        green[k] = ok
        count = count + 1 if ok else 0
        if run and count >= run:
            break
    return green


# --------------------------------------------------------------------------
# level-out targets (altitude)


@nb.njit(cache=True, inline="always")
def _alt_red(n, j, lv, si, vi, test):
    """Level-out target j is red for intruder n: a violation at the whole-second samples of both
    acceleration phases (at each sample's instant, as DAIDALUS' altitude bands test them with ``LOS_at``;
    the other kinematic dimensions test each step's interval), on the constant-rate phase from t1 to
    min(T + t1, t2), or level at the target from t3 + 1 s (horizon T + that time)."""
    B, lookahead = test.B, test.lookahead
    ts, pos, vel = lv.ts, lv.pos, lv.vel
    if lv.ok[j]:
        for m in range(ts.shape[1]):
            if not lv.used[j, m]:
                continue
            tt = ts[j, m]
            if tt >= lookahead:
                continue
            vx, vy, vz = vel[j, m, 0] - vi[n, 0], vel[j, m, 1] - vi[n, 1], vel[j, m, 2] - vi[n, 2]
            sx = pos[j, m, 0] - (si[n, 0] + tt * vi[n, 0]) - tt * vx
            sy = pos[j, m, 1] - (si[n, 1] + tt * vi[n, 1]) - tt * vy
            sz = pos[j, m, 2] - (si[n, 2] + tt * vi[n, 2]) - tt * vz
            # DAIDALUS' LOS_at: a violation at the sample's instant (the conflict volume from B on, the
            # recovery volume up to B); tested here, not in a helper: a call per sample doubles the loop's time
            if tt >= test.B and loss_on_step(test.kind, test.p, n, sx, sy, sz, vx, vy, vz, tt, tt, False):
                return True
            if (
                test.has_rec
                and tt <= test.B
                and loss_on_step(test.rkind, test.rp, n, sx, sy, sz, vx, vy, vz, tt, tt, False)
            ):
                return True
        p1, v1, t1, t2 = lv.p1, lv.v1, lv.t1[j], lv.t2[j]
        t1k = max(t1, 0.0)
        vx, vy, vz = v1[j, 0] - vi[n, 0], v1[j, 1] - vi[n, 1], v1[j, 2] - vi[n, 2]
        sx = p1[j, 0] - t1 * v1[j, 0] - si[n, 0]
        sy = p1[j, 1] - t1 * v1[j, 1] - si[n, 1]
        sz = p1[j, 2] - t1 * v1[j, 2] - si[n, 2]
        if t2 >= B and det_cd(
            test.kind, test.p, n, sx, sy, sz, vx, vy, vz, B, min(test.T[n] + t1k, t2), t1k, lookahead
        ):
            return True
        if (
            test.has_rec
            and t2 >= 0.0
            and det_cd(test.rkind, test.rp, n, sx, sy, sz, vx, vy, vz, 0.0, min(B, t2), t1k, lookahead)
        ):
            return True
    t_end = max(lv.t3[j] + 1.0, 0.0) if lv.ok[j] else 0.0
    lpos, lvel = lv.lpos, lv.lvel
    sx, sy, sz = lpos[j, 0] - si[n, 0], lpos[j, 1] - si[n, 1], lpos[j, 2] - si[n, 2]
    vx, vy, vz = lvel[j, 0] - vi[n, 0], lvel[j, 1] - vi[n, 1], lvel[j, 2] - vi[n, 2]
    return _red_from(test, n, sx, sy, sz, vx, vy, vz, test.T[n] + t_end, t_end)


@nb.njit(cache=True)
def altitude_targets(lv, si, vi, test):
    """Green level-out targets (N, J) (``_alt_red``) and whether any target is red (N,); a target
    with a representative ``rep[j] < j`` (the same manoeuvre up to the lookahead) takes its result.

    Parameters
    ----------
    lv : LevelOut
        The J targets' level-out samples (module docstring).
    si, vi, test
        As :func:`kinematic_side`.

    Returns
    -------
    green : numpy.ndarray
        (N, J) bool.
    red_any : numpy.ndarray
        (N,) bool: some target is red for intruder n.
    """
    J, N = lv.ts.shape[0], si.shape[0]
    rep = lv.rep
    green = np.zeros((N, J), dtype=np.bool_)
    red_any = np.zeros(N, dtype=np.bool_)
    shared = test.B <= test.lookahead  # the representatives' premise: no window reaches past the lookahead
    for n in range(N):
        for j in range(J):
            red = not green[n, rep[j]] if shared and rep[j] < j else _alt_red(n, j, lv, si, vi, test)
            red_any[n] |= red
            green[n, j] = not red
    return green, red_any


@nb.njit(cache=True)
def altitude_targets_all(lv, si, vi, test, prior, run):
    """``prior & altitude_targets(...)[0].all(axis=0)`` with the early exits of ``kinematic_side_all``;
    a representative's result (``altitude_targets``) is computed once and shared.

    Parameters
    ----------
    lv : LevelOut
        The J targets' level-out samples.
    si, vi, test, prior, run
        As :func:`kinematic_side_all` (``prior`` and the result over this loop's candidates).

    Returns
    -------
    numpy.ndarray
        (J,) bool.
    """
    J, N = lv.ts.shape[0], si.shape[0]
    green = np.zeros(J, dtype=np.bool_)
    known = np.full(J, -1, dtype=np.int8)  # a representative's result for every intruder: 1 green, 0 red
    shared = test.B <= test.lookahead
    count = 0
    for j in range(J):
        good = prior[j]
        if good:
            r = lv.rep[j] if shared else j
            if known[r] >= 0:
                good = known[r] == 1
            else:
                for n in range(N):
                    if _alt_red(n, r, lv, si, vi, test):
                        good = False
                        break
                known[r] = 1 if good else 0
        green[j] = good
        count = count + 1 if good else 0
        if run and count >= run:
            break
    return green
