"""Compiled detectors and green-mask loops of the band search (numba).

The band search evaluates a detector on candidate x intruder states many
times per step; numpy's per-operation overhead dominates at those sizes, so
the same equations as :mod:`models.wellclear` (DWC, WCV_TAUMOD + WCV_TCOA)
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
``tests/test_bands_kernels.py``; the loops at the bottom build whole green
masks per manoeuvre side.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from models.air import wcv_sum
from models.air.wcv_kernels import (
    _h_interval,
    _h_violation,
    _v_interval,
    _v_violation,
    _wcv_interval,
    almost_equals,
)


@nb.vectorize(cache=True)
def wcv_violation(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa):
    return _h_violation(sx, sy, vx, vy, dthr, tthr) and _v_violation(sz, vz, zthr, tcoa)


@nb.njit(cache=True)
def _wcv_conflict(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T):
    t_in, t_out = _wcv_interval(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T)
    return t_in < t_out and not almost_equals(t_in, t_out)


@nb.vectorize(cache=True)
def wcv_conflict(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T):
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
    return _cyl_conflict(sx, sy, sz, vx, vy, vz, D, H, B, T)


@nb.njit(cache=True)
def violation(sx, sy, sz, vx, vy, vz, q):
    """Inside the DWC volume row q now (WCV_TAUMOD and WCV_TCOA, with uncertainty WCV_TAUMOD_SUM), one pair."""
    return wcv_sum.violation_at(q, sx, sy, sz, vx, vy, vz, 0.0)


@nb.njit(cache=True)
def loss_start(sx, sy, sz, vx, vy, vz, q, T):
    """(time_in, conflict) of the loss of the DWC volume row q within [0, T], one pair."""
    if wcv_sum.has_errors(q):
        t_in, t_out = wcv_sum.interval(q, sx, sy, sz, vx, vy, vz, 0.0, T)
    else:
        t_in, t_out = _wcv_interval(sx, sy, sz, vx, vy, vz, q[0], q[1], q[2], q[3], 0.0, T)
    return t_in, t_in < t_out and not almost_equals(t_in, t_out)


@nb.njit(cache=True)
def axis_never_close(s, v, params, lookahead, vertical):
    """Per intruder: the vertical (``vertical``) or the horizontal relative motion never enters
    its volume over [0, lookahead] (empty or point interval); params: volume rows (models.air.wcv_sum.ROW)."""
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
# whole green-mask loops (one call per side / dimension): detectors by kind,
# 0 = DWC volume with per-intruder rows (dthr, zthr, tthr, tcoa), 1 = cylinder (D, H)


@nb.njit(cache=True)
def _det_violation_at(kind, p, n, sx, sy, sz, vx, vy, vz, t):
    """Intruder n's volume violated at time t (state given at 0; models.air.wcv_sum.violation_at)."""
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
def _det_cd(kind, p, n, sx, sy, sz, vx, vy, vz, B, T, tsk, lookahead):
    T = min(T, lookahead)
    if tsk > T or B > T:
        return False
    lo = max(B, tsk)
    if almost_equals(lo, T):
        return _det_violation_at(kind, p, n, sx, sy, sz, vx, vy, vz, lo)
    return _det_conflict(kind, p, n, sx, sy, sz, vx, vy, vz, lo, T)


@nb.njit(cache=True)
def _loss_on_step(kind, p, n, sx, sy, sz, vx, vy, vz, t0, t1, step):
    """DAIDALUS LOS_at a manoeuvre sample: a loss anywhere on [t0, t1] of the projection from the
    sample (``step``; what the oracle's bands show) or a violation at t0 itself (what its
    last-time-to-manoeuvre shows)."""
    if step:
        return _det_conflict(kind, p, n, sx, sy, sz, vx, vy, vz, t0, t1)
    return _det_violation_at(kind, p, n, sx, sy, sz, vx, vy, vz, t0)


@nb.njit(cache=True)
def _red_from(kind, p, rkind, rp, has_rec, n, sx, sy, sz, vx, vy, vz, B, T, tsk, lookahead):
    """Negation of DAIDALUS no_CD_future_traj: the conflict volume over [max(B, tsk), T] or,
    with a recovery volume, that one over [tsk, B]."""
    if _det_cd(kind, p, n, sx, sy, sz, vx, vy, vz, B, T, tsk, lookahead):
        return True
    return has_rec and _det_cd(rkind, rp, n, sx, sy, sz, vx, vy, vz, 0.0, B, tsk, lookahead)


@nb.njit(cache=True)
def _kin_first_los(n, sat, vel, t, ts, si, vi, kind, p, B, rkind, rp, has_rec, lookahead, step):
    """First sample of a kinematic side with a loss on the manoeuvre path (K: none)."""
    K = t.shape[0]
    for k in range(K):
        tk = t[k]
        if tk >= lookahead:
            break
        sx, sy, sz = sat[k, 0] - si[n, 0], sat[k, 1] - si[n, 1], sat[k, 2] - si[n, 2]
        vx, vy, vz = vel[k, 0] - vi[n, 0], vel[k, 1] - vi[n, 1], vel[k, 2] - vi[n, 2]
        if tk >= B and _loss_on_step(kind, p, n, sx, sy, sz, vx, vy, vz, tk, tk + ts, step):
            return k
        if has_rec and tk <= B and _loss_on_step(rkind, rp, n, sx, sy, sz, vx, vy, vz, tk, min(tk + ts, B), step):
            return k
    return K


@nb.njit(cache=True)
def _kin_red(n, k, sat, vel, t, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead):
    """Candidate k of a kinematic side is red for intruder n from its manoeuvre point on."""
    tk = t[k]
    sx, sy, sz = sat[k, 0] - si[n, 0], sat[k, 1] - si[n, 1], sat[k, 2] - si[n, 2]
    vx, vy, vz = vel[k, 0] - vi[n, 0], vel[k, 1] - vi[n, 1], vel[k, 2] - vi[n, 2]
    return _red_from(kind, p, rkind, rp, has_rec, n, sx, sy, sz, vx, vy, vz, B, T[n] + tk, tk, lookahead)


@nb.njit(cache=True)
def kinematic_side(sat, vel, t, ts, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead, step):
    """Green candidates (N, K) of one manoeuvre side and whether any candidate is red (N,).

    Candidate k is flown for t[k]; from there the state (sat[k], vel[k]) is
    projected linearly (sat is back-projected to t = 0) over [max(B, t_k), T + t_k];
    a loss on the path itself at any sample up to k (``_loss_on_step``) closes the rest of the side.
    """
    K, N = t.shape[0], si.shape[0]
    green = np.zeros((N, K), dtype=np.bool_)
    red_any = np.zeros(N, dtype=np.bool_)
    for n in range(N):
        first_los = _kin_first_los(n, sat, vel, t, ts, si, vi, kind, p, B, rkind, rp, has_rec, lookahead, step)
        for k in range(K):
            red = _kin_red(n, k, sat, vel, t, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead)
            red_any[n] |= red
            green[n, k] = k < first_los and not red
    return green, red_any


@nb.njit(cache=True)
def kinematic_side_all(sat, vel, t, ts, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead, step, prior, run):
    """Candidates (K,) green for every intruder and in ``prior`` (K,):
    ``prior & kinematic_side(...)[0].all(axis=0)``, each candidate tested only until the first
    intruder that makes it red.  ``run`` > 0: the loop ends once ``run`` consecutive candidates
    are green (the mask then only answers whether such a run exists)."""
    K, N = t.shape[0], si.shape[0]
    first = K
    for n in range(N):
        first = min(first, _kin_first_los(n, sat, vel, t, ts, si, vi, kind, p, B, rkind, rp, has_rec, lookahead, step))
    green = np.zeros(K, dtype=np.bool_)
    count = 0
    for k in range(first):
        ok = prior[k]
        if ok:
            for n in range(N):
                if _kin_red(n, k, sat, vel, t, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead):
                    ok = False
                    break
        green[k] = ok
        count = count + 1 if ok else 0
        if run and count >= run:
            break
    return green


@nb.njit(cache=True)
def _inst_red(n, k, pos, vel, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead):
    return _red_from(
        kind,
        p,
        rkind,
        rp,
        has_rec,
        n,
        pos[k, 0] - si[n, 0],
        pos[k, 1] - si[n, 1],
        pos[k, 2] - si[n, 2],
        vel[k, 0] - vi[n, 0],
        vel[k, 1] - vi[n, 1],
        vel[k, 2] - vi[n, 2],
        B,
        T[n],
        0.0,
        lookahead,
    )


@nb.njit(cache=True)
def instant_side(pos, vel, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead, step):
    """Green candidates (N, K) of instantaneous velocity changes vel[k] from pos."""
    K, N = vel.shape[0], si.shape[0]
    green = np.zeros((N, K), dtype=np.bool_)
    red_any = np.zeros(N, dtype=np.bool_)
    for n in range(N):
        for k in range(K):
            red = _inst_red(n, k, pos, vel, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead)
            red_any[n] |= red
            green[n, k] = not red
    return green, red_any


@nb.njit(cache=True)
def instant_side_all(pos, vel, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead, step, prior, run):
    """``prior & instant_side(...)[0].all(axis=0)`` with the early exits of ``kinematic_side_all``."""
    K, N = vel.shape[0], si.shape[0]
    green = np.zeros(K, dtype=np.bool_)
    count = 0
    for k in range(K):
        ok = prior[k]
        if ok:
            for n in range(N):
                if _inst_red(n, k, pos, vel, si, vi, kind, p, B, T, rkind, rp, has_rec, lookahead):
                    ok = False
                    break
        green[k] = ok
        count = count + 1 if ok else 0
        if run and count >= run:
            break
    return green


@nb.njit(cache=True)
def _alt_red(
    n,
    j,
    ts,
    used,
    pos,
    vel,
    p1,
    v1,
    t1,
    t2,
    t3,
    ok,
    lpos,
    lvel,
    si,
    vi,
    kind,
    p,
    B,
    T,
    rkind,
    rp,
    has_rec,
    lookahead,
    step,
):
    """Level-out target j is red for intruder n: a loss at the whole-second samples of both
    acceleration phases (each on [t_i, t_i + 1]), on the constant-rate phase from t1 to
    min(T + t1, t2), or level at the target from t3 + 1 s (horizon T + that time)."""
    M = ts.shape[1]
    if ok[j]:
        for m in range(M):
            if not used[j, m]:
                continue
            tt = ts[j, m]
            if tt >= lookahead:
                continue
            vx, vy, vz = vel[j, m, 0] - vi[n, 0], vel[j, m, 1] - vi[n, 1], vel[j, m, 2] - vi[n, 2]
            sx = pos[j, m, 0] - (si[n, 0] + tt * vi[n, 0]) - tt * vx
            sy = pos[j, m, 1] - (si[n, 1] + tt * vi[n, 1]) - tt * vy
            sz = pos[j, m, 2] - (si[n, 2] + tt * vi[n, 2]) - tt * vz
            if tt >= B and _loss_on_step(kind, p, n, sx, sy, sz, vx, vy, vz, tt, tt + 1.0, step):
                return True
            if has_rec and tt <= B and _loss_on_step(rkind, rp, n, sx, sy, sz, vx, vy, vz, tt, min(tt + 1.0, B), step):
                return True
        t1k = max(t1[j], 0.0)
        vx, vy, vz = v1[j, 0] - vi[n, 0], v1[j, 1] - vi[n, 1], v1[j, 2] - vi[n, 2]
        sx = p1[j, 0] - t1[j] * v1[j, 0] - si[n, 0]
        sy = p1[j, 1] - t1[j] * v1[j, 1] - si[n, 1]
        sz = p1[j, 2] - t1[j] * v1[j, 2] - si[n, 2]
        if t2[j] >= B and _det_cd(kind, p, n, sx, sy, sz, vx, vy, vz, B, min(T[n] + t1k, t2[j]), t1k, lookahead):
            return True
        if (
            has_rec
            and t2[j] >= 0.0
            and _det_cd(rkind, rp, n, sx, sy, sz, vx, vy, vz, 0.0, min(B, t2[j]), t1k, lookahead)
        ):
            return True
    t_end = max(t3[j] + 1.0, 0.0) if ok[j] else 0.0
    return _red_from(
        kind,
        p,
        rkind,
        rp,
        has_rec,
        n,
        lpos[j, 0] - si[n, 0],
        lpos[j, 1] - si[n, 1],
        lpos[j, 2] - si[n, 2],
        lvel[j, 0] - vi[n, 0],
        lvel[j, 1] - vi[n, 1],
        lvel[j, 2] - vi[n, 2],
        B,
        T[n] + t_end,
        t_end,
        lookahead,
    )


@nb.njit(cache=True)
def altitude_targets(
    ts,
    used,
    pos,
    vel,
    p1,
    v1,
    t1,
    t2,
    t3,
    ok,
    rep,
    lpos,
    lvel,
    si,
    vi,
    kind,
    p,
    B,
    T,
    rkind,
    rp,
    has_rec,
    lookahead,
    step,
):
    """Green level-out targets (N, J) (``_alt_red``) and whether any target is red (N,); a target
    with a representative ``rep[j] < j`` (the same manoeuvre up to the lookahead) takes its result."""
    J, N = ts.shape[0], si.shape[0]
    green = np.zeros((N, J), dtype=np.bool_)
    red_any = np.zeros(N, dtype=np.bool_)
    shared = B <= lookahead  # the representatives' premise: no window reaches past the lookahead
    for n in range(N):
        for j in range(J):
            if shared and rep[j] < j:
                red = not green[n, rep[j]]
            else:
                red = _alt_red(
                    n,
                    j,
                    ts,
                    used,
                    pos,
                    vel,
                    p1,
                    v1,
                    t1,
                    t2,
                    t3,
                    ok,
                    lpos,
                    lvel,
                    si,
                    vi,
                    kind,
                    p,
                    B,
                    T,
                    rkind,
                    rp,
                    has_rec,
                    lookahead,
                    step,
                )
            red_any[n] |= red
            green[n, j] = not red
    return green, red_any


@nb.njit(cache=True)
def altitude_targets_all(
    ts,
    used,
    pos,
    vel,
    p1,
    v1,
    t1,
    t2,
    t3,
    ok,
    rep,
    lpos,
    lvel,
    si,
    vi,
    kind,
    p,
    B,
    T,
    rkind,
    rp,
    has_rec,
    lookahead,
    step,
    prior,
    run,
):
    """``prior & altitude_targets(...)[0].all(axis=0)`` with the early exits of ``kinematic_side_all``;
    a representative's result (``altitude_targets``) is computed once and shared."""
    J, N = ts.shape[0], si.shape[0]
    green = np.zeros(J, dtype=np.bool_)
    known = np.full(J, -1, dtype=np.int8)  # a representative's result for every intruder: 1 green, 0 red
    shared = B <= lookahead
    count = 0
    for j in range(J):
        good = prior[j]
        if good:
            r = rep[j] if shared else j
            if known[r] >= 0:
                good = known[r] == 1
            else:
                for n in range(N):
                    if _alt_red(
                        n,
                        r,
                        ts,
                        used,
                        pos,
                        vel,
                        p1,
                        v1,
                        t1,
                        t2,
                        t3,
                        ok,
                        lpos,
                        lvel,
                        si,
                        vi,
                        kind,
                        p,
                        B,
                        T,
                        rkind,
                        rp,
                        has_rec,
                        lookahead,
                        step,
                    ):
                        good = False
                        break
                known[r] = 1 if good else 0
        green[j] = good
        count = count + 1 if good else 0
        if run and count >= run:
            break
    return green


def load_type_registry() -> None:
    """Numba's first call of any compiled function loads its type registry (about 0.4 s, scipy.linalg
    included); one scalar call lets a caller do that while other work runs elsewhere."""
    loss_start(0.0, 1.0, 0.0, 0.0, 0.0, 0.0, np.array([1.0, 1.0, 1.0, 0.0]), 1.0)
