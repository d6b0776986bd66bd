"""DAA Well Clear with sensor uncertainty mitigation (SUM): DAIDALUS v2.0.4 ``WCV_TAUMOD_SUM``, compiled.

A pair's uncertainty enters as four error radii (SI), each a z-score times the sum of the two
aircraft's standard deviations (``WCV_TAUMOD_SUM.relative*Error``):

* horizontal position  s_err  = z_hpos (sigma_h,own + sigma_h,intr),
  sigma_h = sqrt(lambda_max) of the 2x2 position covariance (``SUMData.horizontal_uncertainty``:
  lambda_max = (var_x + var_y)/2 + sqrt(((var_x + var_y)/2)^2 - (var_x var_y - cov^2)),
  cov = sign(s_EN) s_EN^2);
* vertical position    sz_err = z_vpos (sigma_z,own + sigma_z,intr);
* horizontal velocity  v_err  = z_hvel(r) (sigma_vh,own + sigma_vh,intr), the z-score falling
  linearly from ``z_max`` at range 0 to ``z_min`` at ``z_dist`` (r = max(range - s_err, 0));
* vertical speed       vz_err = z_vvel (sigma_vz,own + sigma_vz,intr).

With every radius zero the detector is WCV_TAUMOD itself; otherwise each radius is at least 0.001
(DAIDALUS ``MinError``, internal units = SI).  The loss interval within [B, T] is the intersection of

* the vertical one: the union over the boxes sz in [sz - sz_err, sz + sz_err], vz in
  [vz - vz_err, vz + vz_err] of WCV_TCOA's interval, split at sz = 0 and vz = 0
  (``vertical_WCV_uncertain_full_interval_*``);
* the horizontal one, from t = 0: entry 0 when the pair is in WCV or within DTHR + s_err; else the
  earlier of the nominal entry and the entry of the "optimal pair" -- the position and velocity
  inside their error discs that approach soonest, found from the tangent lines of the two discs
  (``optimal_wcv_pair``); exit where |s + t v| = DTHR + s_err with speed |v| - v_err
  (``Theta_D_uncertain``).

A violation at time t is a loss interval over [t, t + 1] starting at t (DAIDALUS
``Detection3D.conflictWithTrafficState`` with B = T), evaluated from the unshifted state: the
range-dependent velocity z-score is the one of the state handed over.

Volume rows (:data:`ROW`): dthr, zthr, tthr, tcoa (m, m, s, s), then s_err, sz_err, the velocity
sigma sum (before its z-score), vz_err, z_min, z_max, z_dist (m); a row whose four errors are zero
is the plain WCV_TAUMOD volume.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from models.air.wellclear.kernels import (
    _h_interval,
    _h_violation,
    _v_interval,
    _v_violation,
    _wcv_interval,
    almost_equals,
)

ROW = 11  # the width of a volume row
PLAIN = 4  # the WCV_TAUMOD thresholds at its start
MIN_ERROR = 0.001  # DAIDALUS WCV_TAUMOD_SUM.MinError, SI


# --------------------------------------------------------------------------
# 2-D helpers (DAIDALUS Vect2 / TangentLine)


@nb.njit(cache=True)
def _hat(x, y):
    n = math.hypot(x, y)
    if n == 0.0:
        return 0.0, 0.0
    return x / n, y / n


@nb.njit(cache=True)
def _det(ax, ay, bx, by):
    return ax * by - ay * bx


@nb.njit(cache=True)
def _tangent(sx, sy, D, eps):
    """DAIDALUS TangentLine(s, D, eps): direction from s to the tangent point of the disc of radius D
    about the origin (the point itself when s lies on the circle)."""
    sq_s = sx * sx + sy * sy
    sq_d = D * D
    if almost_equals(sq_s, sq_d):
        return eps * sy, -eps * sx
    delta = sq_s - sq_d
    if delta >= 0.0:
        alpha = sq_d / sq_s
        beta = D * math.sqrt(max(delta, 0.0)) / sq_s
        qx, qy = alpha * sx + eps * beta * sy, alpha * sy - eps * beta * sx
        if qx == 0.0 and qy == 0.0:
            return 0.0, 0.0
        return qx - sx, qy - sy
    return 0.0, 0.0


@nb.njit(cache=True)
def _sumof(v1x, v1y, v2x, v2y, wx, wy):
    """w lies in the cone spanned by v1 and v2."""
    d21 = _det(v2x, v2y, v1x, v1y)
    return _det(wx, wy, v1x, v1y) * d21 >= 0.0 and _det(wx, wy, v2x, v2y) * d21 <= 0.0


@nb.njit(cache=True)
def _avg(ax, ay, bx, by):
    return _hat(ax + bx, ay + by)


@nb.njit(cache=True)
def _optimal_pair(v1x, v1y, v2x, v2y, w1x, w1y, w2x, w2y):
    """DAIDALUS optimal_pair: the two closest directions of the cones (v1, v2) and (w1, w2) -- one cone
    inside the other (its mean direction), the cones overlapping (the mean of the two edges inside the
    other cone, tried v1/w1, v1/w2, v2/w1, v2/w2), else the two edges with the largest dot product."""
    if _sumof(v1x, v1y, v2x, v2y, w1x, w1y) and _sumof(v1x, v1y, v2x, v2y, w2x, w2y):
        ax, ay = _avg(w1x, w1y, w2x, w2y)
        return ax, ay, ax, ay
    if _sumof(w1x, w1y, w2x, w2y, v1x, v1y) and _sumof(w1x, w1y, w2x, w2y, v2x, v2y):
        ax, ay = _avg(v1x, v1y, v2x, v2y)
        return ax, ay, ax, ay
    vs, ws = ((v1x, v1y), (v2x, v2y)), ((w1x, w1y), (w2x, w2y))
    for v in vs:
        for w in ws:
            if _sumof(w1x, w1y, w2x, w2y, v[0], v[1]) and _sumof(v1x, v1y, v2x, v2y, w[0], w[1]):
                ax, ay = _avg(v[0], v[1], w[0], w[1])
                return ax, ay, ax, ay
    best, bv, bw = -math.inf, vs[0], ws[0]
    for v in vs:
        for w in ws:
            d = v[0] * w[0] + v[1] * w[1]
            if d > best:  # the first of equal dot products, as DAIDALUS's >= chain picks it
                best, bv, bw = d, v, w
    return bv[0], bv[1], bw[0], bw[1]


@nb.njit(cache=True)
def _optimal_wcv_pair(sx, sy, vx, vy, s_err, v_err):
    """DAIDALUS optimal_wcv_pair(s, v, s_err, v_err, -1, -1): the position of norm |s| - s_err and the
    velocity of norm |v| + v_err, in the directions that close the pair soonest."""
    t1x, t1y = _tangent(sx, sy, s_err, -1.0)
    t2x, t2y = _tangent(sx, sy, s_err, 1.0)
    v1x, v1y = _hat(t1x, t1y)
    v2x, v2y = _hat(t2x, t2y)
    u1x, u1y = _tangent(-vx, -vy, v_err, -1.0)
    u2x, u2y = _tangent(-vx, -vy, v_err, 1.0)
    w1x, w1y = _hat(u1x, u1y)
    w2x, w2y = _hat(u2x, u2y)
    ax, ay, bx, by = _optimal_pair(v1x, v1y, v2x, v2y, w1x, w1y, w2x, w2y)
    sn = math.hypot(sx, sy) - s_err
    vn = math.hypot(vx, vy) + v_err
    return -ax * sn, -ay * sn, bx * vn, by * vn


# --------------------------------------------------------------------------
# the horizontal interval


@nb.njit(cache=True)
def _h_entry(sx, sy, vx, vy, dthr, tthr, s_err, v_err, T):
    if _h_violation(sx, sy, vx, vy, dthr, tthr) or sx * sx + sy * sy <= (dthr + s_err) ** 2:
        return 0.0
    if vx * vx + vy * vy <= v_err * v_err:
        hx, hy = _hat(sx, sy)
        sn, vn = math.hypot(sx, sy) - s_err, -(math.hypot(vx, vy) + v_err)
        t_in, t_out = _h_interval(T, hx * sn, hy * sn, hx * vn, hy * vn, dthr, tthr)
        return T + 1.0 if t_out < t_in else t_in
    ox, oy, wx, wy = _optimal_wcv_pair(sx, sy, vx, vy, s_err, v_err)
    if ox * wx + oy * wy < 0.0:
        return min(_h_interval(T, sx, sy, vx, vy, dthr, tthr)[0], _h_interval(T, ox, oy, wx, wy, dthr, tthr)[0])
    return T + 1.0


@nb.njit(cache=True)
def _root(a, b, c, eps):
    """DAIDALUS Util.root: a root of a t^2 + b t + c (eps = -1 the smaller, +1 the larger), NaN if none."""
    if a == 0.0 and b == 0.0:
        return math.nan
    if a == 0.0:
        return -c / b
    sqb, ac = b * b, 4.0 * a * c
    if almost_equals(sqb, ac) or sqb > ac:
        return (-b + eps * math.sqrt(max(sqb - ac, 0.0))) / (2.0 * a)
    return math.nan


@nb.njit(cache=True)
def _h_exit(sx, sy, vx, vy, dthr, tthr, s_err, v_err, T):
    slow = vx * vx + vy * vy <= v_err * v_err
    if slow and sx * sx + sy * sy <= (dthr + s_err) ** 2:
        return T
    if slow:
        hx, hy = _hat(sx, sy)
        sn, vn = math.hypot(sx, sy) - s_err, -(math.hypot(vx, vy) + v_err)
        t_in, t_out = _h_interval(T, hx * sn, hy * sn, hx * vn, hy * vn, dthr, tthr)
        return -1.0 if t_out < t_in else T
    D = dthr + s_err
    rt = _root(vx * vx + vy * vy - v_err * v_err, 2.0 * (sx * vx + sy * vy - v_err * D), sx * sx + sy * sy - D * D, 1.0)
    return rt if math.isfinite(rt) else -1.0


@nb.njit(cache=True)
def _h_uncertain(sx, sy, vx, vy, dthr, tthr, s_err, v_err, T):
    """(time_in, time_out) of the horizontal loss within [0, T]; empty is (inf, -inf)."""
    t_in = _h_entry(sx, sy, vx, vy, dthr, tthr, s_err, v_err, T)
    t_out = _h_exit(sx, sy, vx, vy, dthr, tthr, s_err, v_err, T)
    if t_in > T or t_out < 0.0 or t_in > t_out:
        return math.inf, -math.inf
    return max(0.0, t_in), min(T, t_out)


# --------------------------------------------------------------------------
# the vertical interval


@nb.njit(cache=True)
def _union(a_in, a_out, b_in, b_out, only_a, only_b):
    if only_a or b_in > b_out:
        return a_in, a_out
    if only_b or a_in > a_out:
        return b_in, b_out
    return min(a_in, b_in), max(a_out, b_out)


@nb.njit(cache=True)
def _v_szpos(T, minsz, maxsz, minvz, maxvz, zthr, tcoa):
    """Loss interval over the box of vertical states with sz >= 0 (``..._full_interval_szpos``)."""
    only_pos = minvz >= 0.0
    only_neg = not only_pos and maxvz <= 0.0
    p_in, p_out = math.inf, -math.inf
    if not only_neg:
        p_in, p_out = _v_interval(0.0, T, minsz, max(minvz, 0.0), zthr, tcoa)
    n_in, n_out = math.inf, -math.inf
    if not only_pos:
        e_in, e_out = _v_interval(0.0, T, minsz, minvz, zthr, tcoa)
        x_in, x_out = _v_interval(0.0, T, maxsz, min(maxvz, 0.0), zthr, tcoa)
        if e_in > e_out:
            n_in, n_out = math.inf, -math.inf
        elif x_in > x_out:
            n_in, n_out = e_in, T
        else:
            n_in, n_out = e_in, x_out
    return _union(p_in, p_out, n_in, n_out, only_pos, only_neg)


@nb.njit(cache=True)
def _v_uncertain(B, T, sz, vz, zthr, tcoa, sz_err, vz_err):
    """(time_in, time_out) of the vertical loss within [B, T] over the error box; empty is (inf, -inf)."""
    minsz, maxsz, minvz, maxvz = sz - sz_err, sz + sz_err, vz - vz_err, vz + vz_err
    only_pos = minsz >= 0.0
    only_neg = not only_pos and maxsz <= 0.0
    p_in, p_out = math.inf, -math.inf
    if not only_neg:
        p_in, p_out = _v_szpos(T, max(minsz, 0.0), maxsz, minvz, maxvz, zthr, tcoa)
    n_in, n_out = math.inf, -math.inf
    if not only_pos:
        n_in, n_out = _v_szpos(T, -min(maxsz, 0.0), -minsz, -maxvz, -minvz, zthr, tcoa)
    t_in, t_out = _union(p_in, p_out, n_in, n_out, only_pos, only_neg)
    if t_in > t_out or t_out < B:
        return math.inf, -math.inf
    return max(B, t_in), min(T, t_out)


# --------------------------------------------------------------------------
# the detector on a volume row


@nb.njit(cache=True)
def has_errors(q):
    """The row carries uncertainty (any of its four error terms non-zero).

    Parameters
    ----------
    q : numpy.ndarray
        float (ROW,): a volume row (the module docstring).

    Returns
    -------
    bool
        True when the row is a WCV_TAUMOD_SUM volume, False for a plain WCV_TAUMOD one.
    """
    return q.shape[0] > PLAIN and (q[4] != 0.0 or q[5] != 0.0 or q[6] != 0.0 or q[7] != 0.0)


@nb.njit(cache=True)
def _errors(q, sx, sy):
    """The four error radii of row q at relative horizontal position (sx, sy)."""
    s_err = q[4]
    rng = max(math.hypot(sx, sy) - s_err, 0.0)
    z_min, z_max, z_dist = q[8], q[9], q[10]
    z = z_min if rng >= z_dist else (1.0 - rng / z_dist) * z_max + (rng / z_dist) * z_min
    sz_err, v_err, vz_err = q[5], z * q[6], q[7]
    if s_err == 0.0 and sz_err == 0.0 and v_err == 0.0 and vz_err == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    return max(s_err, MIN_ERROR), max(sz_err, MIN_ERROR), max(v_err, MIN_ERROR), max(vz_err, MIN_ERROR)


@nb.njit(cache=True)
def interval(q, sx, sy, sz, vx, vy, vz, B, T):
    """(time_in, time_out) of the loss of row q's volume within [B, T]
    (``WCV_TAUMOD_SUM.conflictDetectionWithTrafficState``); empty: time_in > time_out.

    Parameters
    ----------
    q : numpy.ndarray
        float (ROW,): a volume row (the module docstring).
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, at time 0.
    B, T : float
        The interval searched (s).

    Returns
    -------
    tuple of float
        (time_in, time_out) (s).
    """
    s_err, sz_err, v_err, vz_err = _errors(q, sx, sy)
    if s_err == 0.0 and sz_err == 0.0 and v_err == 0.0 and vz_err == 0.0:
        return _wcv_interval(sx, sy, sz, vx, vy, vz, q[0], q[1], q[2], q[3], B, T)
    v_in, v_out = _v_uncertain(B, T, sz, vz, q[1], q[3], sz_err, vz_err)
    if v_in > v_out:
        return v_in, v_out
    h_in, h_out = _h_uncertain(sx, sy, vx, vy, q[0], q[2], s_err, v_err, T)
    if h_in > h_out:
        return h_in, h_out
    if h_out < B:
        return math.inf, -math.inf
    return max(v_in, h_in), min(v_out, h_out)


@nb.njit(cache=True)
def conflict(q, sx, sy, sz, vx, vy, vz, B, T):
    """A loss of row q's volume within [B, T] (DAIDALUS ``LossData.conflict``).

    Parameters
    ----------
    q : numpy.ndarray
        float (ROW,): a volume row (the module docstring).
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, at time 0.
    B, T : float
        The interval searched (s).

    Returns
    -------
    bool
        time_in < time_out, the two not almost equal (DAIDALUS' PRECISION13).
    """
    t_in, t_out = interval(q, sx, sy, sz, vx, vy, vz, B, T)
    return t_in < t_out and not almost_equals(t_in, t_out)


@nb.njit(cache=True)
def violation_at(q, sx, sy, sz, vx, vy, vz, t):
    """Row q's volume violated at time t (the pair's state given at 0): DAIDALUS
    ``violationAtWithTrafficState``.  Without uncertainty, the WCV_TAUMOD/WCV_TCOA test of the state
    projected to t; with it, a loss over [t, t + 1] entered at t.

    Parameters
    ----------
    q : numpy.ndarray
        float (ROW,): a volume row (the module docstring).
    sx, sy, sz, vx, vy, vz : float
        Relative position (m) and velocity (m/s), own - intruder, at time 0.
    t : float
        The time of the test (s).

    Returns
    -------
    bool
        The volume is violated at t.
    """
    if not has_errors(q):
        px, py, pz = sx + t * vx, sy + t * vy, sz + t * vz
        return _h_violation(px, py, vx, vy, q[0], q[2]) and _v_violation(pz, vz, q[1], q[3])
    t_in, t_out = interval(q, sx, sy, sz, vx, vy, vz, t, t + 1.0)
    return t_in < t_out and not almost_equals(t_in, t_out) and almost_equals(t_in, t)


@nb.njit(cache=True)
def axis_interval(q, s, v, T, vertical):
    """The vertical (``vertical``) or the horizontal loss interval alone over [0, T] of row q, state s, v (3,).

    Parameters
    ----------
    q : numpy.ndarray
        float (ROW,): a volume row (the module docstring).
    s, v : numpy.ndarray
        float (3,): relative position (m) and velocity (m/s).
    T : float
        The end of the interval (s).
    vertical : bool
        The vertical interval (True) or the horizontal one.

    Returns
    -------
    tuple of float
        (time_in, time_out) (s); empty: time_in > time_out.
    """
    s_err, sz_err, v_err, vz_err = _errors(q, s[0], s[1])
    if vertical:
        return _v_uncertain(0.0, T, s[2], v[2], q[1], q[3], sz_err, vz_err)
    return _h_uncertain(s[0], s[1], v[0], v[1], q[0], q[2], s_err, v_err, T)


@nb.njit(cache=True)
def intervals(rows, s, v, T):
    """Per row i: (time_in, time_out) of the loss of volume rows[i] over [0, T[i]] for relative
    states s, v (N, 3).

    Parameters
    ----------
    rows : numpy.ndarray
        float (N, ROW): one volume row per pair.
    s, v : numpy.ndarray
        float (N, 3): relative positions (m) and velocities (m/s).
    T : numpy.ndarray
        float (N,): each pair's lookahead (s).

    Returns
    -------
    numpy.ndarray
        float (N, 2): time_in, time_out (s) per pair.
    """
    n = s.shape[0]
    out = np.empty((n, 2))
    for i in range(n):
        out[i, 0], out[i, 1] = interval(rows[i], s[i, 0], s[i, 1], s[i, 2], v[i, 0], v[i, 1], v[i, 2], 0.0, T[i])
    return out
