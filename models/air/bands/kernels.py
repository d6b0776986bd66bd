"""Compiled detectors of the band search (numba).

The band search evaluates a detector on candidate x intruder states many
times per step; numpy's per-operation overhead dominates at those sizes, so
the same equations as :mod:`models.air.wellclear.dwc` (DWC, WCV_TAUMOD + WCV_TCOA)
and a cylinder (DAIDALUS CD3D) are compiled here.  The detectors take the
relative state (own - intruder) at t = 0 and the volume:

* violation -- inside the volume at t = 0;
* conflict  -- a loss of the volume within [B, T] (DAIDALUS
  ``LossData.conflict``: time_in < time_out, not almost equal);
* cd        -- DAIDALUS ``CD_future_traj`` from manoeuvre time tsk: T clipped
  to the lookahead, false when tsk > T or B > T, the window [max(B, tsk), T],
  a degenerate window tested as a violation at its start.

``wcv_violation``, ``wcv_conflict`` and ``cyl_conflict`` are broadcasting
ufuncs of the first two, checked against the numpy model in
``tests/models/test_bands_kernels.py``; the detectors by kind at the bottom are what the
green-mask loops of :mod:`models.air.bands.loops` call.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from models.air.wellclear import sum as wcv_sum
from models.air.wellclear.kernels import (
    _h_interval,
    _h_violation,
    _v_interval,
    _v_violation,
    _wcv_interval,
    almost_equals,
)


@nb.vectorize(cache=True)
def wcv_violation(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa):
    """WCV_TAUMOD and WCV_TCOA violated now, one pair, compiled.

    Parameters
    ----------
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, one pair.
    dthr, zthr, tthr, tcoa : float
        The volume (m, m, s, s).

    Returns
    -------
    bool
    """
    return _h_violation(sx, sy, vx, vy, dthr, tthr) and _v_violation(sz, vz, zthr, tcoa)


@nb.njit(cache=True)
def _wcv_conflict(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T):
    t_in, t_out = _wcv_interval(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T)
    return t_in < t_out and not almost_equals(t_in, t_out)


@nb.vectorize(cache=True)
def wcv_conflict(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T):
    """A loss of the WCV_TAUMOD volume within [B, T], one pair, compiled.

    Parameters
    ----------
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, one pair.
    dthr, zthr, tthr, tcoa : float
        The volume (m, m, s, s).
    B, T : float
        The interval searched (s).

    Returns
    -------
    bool
    """
    return _wcv_conflict(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T)


@nb.njit(cache=True)
def _cyl_conflict(sx, sy, sz, vx, vy, vz, D, H, B, T):
    a = vx * vx + vy * vy
    b = sx * vx + sy * vy
    c = sx * sx + sy * sy - D * D
    if a > 0.0:
        disc = b * b - a * c
        if disc <= 0.0:
            return False
        r = math.sqrt(disc)
        h_in, h_out = (-b - r) / a, (-b + r) / a
    elif c < 0.0:
        h_in, h_out = -math.inf, math.inf
    else:
        return False
    if vz != 0.0:
        z1, z2 = (-H - sz) / vz, (H - sz) / vz
        v_in, v_out = min(z1, z2), max(z1, z2)
    elif abs(sz) < H:
        v_in, v_out = -math.inf, math.inf
    else:
        return False
    return max(h_in, v_in, B) < min(h_out, v_out, T)


@nb.vectorize(cache=True)
def cyl_conflict(sx, sy, sz, vx, vy, vz, D, H, B, T):
    """A loss of the (D, H) cylinder within [B, T], one pair, compiled (the recovery bands' volume).

    Parameters
    ----------
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, one pair.
    D, H : float
        The cylinder's radius and half height (m).
    B, T : float
        The interval searched (s).

    Returns
    -------
    bool
    """
    return _cyl_conflict(sx, sy, sz, vx, vy, vz, D, H, B, T)


@nb.njit(cache=True)
def violation(sx, sy, sz, vx, vy, vz, q):
    """Inside the DWC volume row q now (WCV_TAUMOD and WCV_TCOA, with uncertainty WCV_TAUMOD_SUM), one pair.

    Parameters
    ----------
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, one pair.
    q : numpy.ndarray
        A volume row (``models.air.wellclear.sum.ROW``).

    Returns
    -------
    bool
    """
    return wcv_sum.violation_at(q, sx, sy, sz, vx, vy, vz, 0.0)


@nb.njit(cache=True)
def loss_start(sx, sy, sz, vx, vy, vz, q, T):
    """(time_in, conflict) of the loss of the DWC volume row q within [0, T], one pair.

    Parameters
    ----------
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, one pair.
    q : numpy.ndarray
        A volume row.
    T : float
        The end of the interval (s).

    Returns
    -------
    tuple
        The loss's entry time (s) and whether there is a loss.
    """
    if wcv_sum.has_errors(q):
        t_in, t_out = wcv_sum.interval(q, sx, sy, sz, vx, vy, vz, 0.0, T)
    else:
        t_in, t_out = _wcv_interval(sx, sy, sz, vx, vy, vz, q[0], q[1], q[2], q[3], 0.0, T)
    return t_in, t_in < t_out and not almost_equals(t_in, t_out)


@nb.njit(cache=True)
def axis_never_close(s, v, params, lookahead, vertical):
    """Per intruder: the vertical (``vertical``) or the horizontal relative motion never enters
    its volume over [0, lookahead] (empty or point interval); params: volume rows (models.air.wellclear.sum.ROW).

    Parameters
    ----------
    s, v : numpy.ndarray
        float (N, 3): relative positions (m) and velocities (m/s).
    params : numpy.ndarray
        float (N or 1, ROW): the intruders' volume rows.
    lookahead : float
        The lookahead (s).
    vertical : bool
        The vertical axis (True) or the horizontal one.

    Returns
    -------
    numpy.ndarray
        bool (N,).
    """
    n = s.shape[0]
    out = np.empty(n, dtype=np.bool_)
    for i in range(n):
        q = params[min(i, params.shape[0] - 1)]
        if wcv_sum.has_errors(q):  # the error radii at the current range (unchanged on that axis)
            t_in, t_out = wcv_sum.axis_interval(q, s[i], v[i], lookahead, vertical)
        elif vertical:
            t_in, t_out = _v_interval(0.0, lookahead, s[i, 2], v[i, 2], q[1], q[3])
        else:
            t_in, t_out = _h_interval(lookahead, s[i, 0], s[i, 1], v[i, 0], v[i, 1], q[0], q[2])
        out[i] = t_in > t_out or almost_equals(t_in, t_out)
    return out


# --------------------------------------------------------------------------
# detectors by kind for the green-mask loops (models.air.bands.loops):
# 0 = DWC volume with per-intruder rows (dthr, zthr, tthr, tcoa), 1 = cylinder (D, H)


@nb.njit(cache=True)
def _det_violation_at(kind, p, n, sx, sy, sz, vx, vy, vz, t):
    """Intruder n's volume violated at time t (state given at 0; models.air.wellclear.sum.violation_at)."""
    q = p[min(n, p.shape[0] - 1)]
    if kind == 0:
        return wcv_sum.violation_at(q, sx, sy, sz, vx, vy, vz, t)
    px, py, pz = sx + t * vx, sy + t * vy, sz + t * vz
    return px * px + py * py < q[0] * q[0] and abs(pz) < q[1]


@nb.njit(cache=True)
def _det_conflict(kind, p, n, sx, sy, sz, vx, vy, vz, B, T):
    q = p[min(n, p.shape[0] - 1)]
    if kind == 0:
        if wcv_sum.has_errors(q):
            return wcv_sum.conflict(q, sx, sy, sz, vx, vy, vz, B, T)
        return _wcv_conflict(sx, sy, sz, vx, vy, vz, q[0], q[1], q[2], q[3], B, T)
    return _cyl_conflict(sx, sy, sz, vx, vy, vz, q[0], q[1], B, T)


@nb.njit(cache=True)
def det_cd(kind, p, n, sx, sy, sz, vx, vy, vz, B, T, tsk, lookahead):
    """DAIDALUS ``CD_future_traj`` of intruder n's volume from manoeuvre time tsk (module docstring).

    Parameters
    ----------
    kind : int
        The volume: 0 DWC (``p`` rows of models.air.wellclear.sum.ROW per intruder), 1 a cylinder (``p`` (1, 2): D, H in m).
    p : numpy.ndarray
        The volume's parameter rows.
    n : int
        The intruder's row of ``p`` (DWC).
    sx, sy, sz, vx, vy, vz : float
        The relative state (own - intruder) at t = 0: position (m) and velocity (m/s).
    B, T : float
        The detection window (s); T is clipped to the lookahead.
    tsk : float
        The manoeuvre time (s): the window starts at max(B, tsk).
    lookahead : float
        The band lookahead (s).

    Returns
    -------
    bool
        A loss of the volume within the window (false when tsk > T or B > T).
    """
    T = min(T, lookahead)
    if tsk > T or B > T:
        return False
    lo = max(B, tsk)
    if almost_equals(lo, T):
        return _det_violation_at(kind, p, n, sx, sy, sz, vx, vy, vz, lo)
    return _det_conflict(kind, p, n, sx, sy, sz, vx, vy, vz, lo, T)


@nb.njit(cache=True)
def loss_on_step(kind, p, n, sx, sy, sz, vx, vy, vz, t0, t1, step):
    """DAIDALUS LOS_at a manoeuvre sample: a loss anywhere on [t0, t1] of the projection from the
    sample (``step``; what the oracle's bands show) or a violation at t0 itself (what its
    last-time-to-manoeuvre shows).

    Parameters
    ----------
    kind, p, n, sx, sy, sz, vx, vy, vz
        The volume, its rows, the intruder's row and the relative state, as :func:`det_cd`.
    t0, t1 : float
        The sample's time and the next sample's (s).
    step : bool
        Test the whole step [t0, t1] (else the instant t0).

    Returns
    -------
    bool
        A loss on the step, or a violation at t0.
    """
    if step:
        return _det_conflict(kind, p, n, sx, sy, sz, vx, vy, vz, t0, t1)
    return _det_violation_at(kind, p, n, sx, sy, sz, vx, vy, vz, t0)


def load_type_registry() -> None:
    """Numba's first call of any compiled function loads its type registry (about 0.4 s, scipy.linalg
    included); one scalar call lets a caller do that while other work runs elsewhere.

    Returns
    -------
    None
    """
    loss_start(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, np.array([1.0, 1.0, 1.0, 0.0]), 1.0)
