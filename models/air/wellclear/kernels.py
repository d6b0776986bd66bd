"""The DWC volume's primitives, compiled (numba): the DAIDALUS v2.0.4 WCV_TAUMOD horizontal and WCV_TCOA
vertical tests and loss intervals of one relative state (own - intruder, SI), the same equations as the
vectorised numpy model :mod:`models.air.wellclear.dwc`.  The band search (:mod:`models.air.bands.kernels`) and
the sensor-uncertainty detector (:mod:`models.air.wellclear.sum`) are built on them.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

_ULPS = 16348.0


@nb.njit(cache=True)
def almost_equals(a, b):
    """a ~= b within 16348 units in the last place (DAIDALUS PRECISION13), compiled.

    Parameters
    ----------
    a, b : float
        The two doubles.

    Returns
    -------
    bool
        Equal; or both within 1e-13 of 0 with one exactly 0; or finite, of one sign, and within
        16348 ulps of the larger.
    """
    if a == b:
        return True
    if (a == 0.0 or b == 0.0) and abs(a) < 1e-13 and abs(b) < 1e-13:
        return True
    if not (math.isfinite(a) and math.isfinite(b)) or (a < 0.0) != (b < 0.0):
        return False
    m, e = math.frexp(max(abs(a), abs(b)))
    return abs(a - b) <= _ULPS * math.ldexp(1.0, e - 53)


@nb.njit(cache=True)
def _h_violation(sx, sy, vx, vy, dthr, tthr):
    if math.hypot(sx, sy) <= dthr:
        return True
    sdotv = sx * vx + sy * vy
    if sdotv >= 0.0:
        return False
    tm = (dthr * dthr - (sx * sx + sy * sy)) / sdotv
    vv = vx * vx + vy * vy
    t = -sdotv / vv if vv != 0.0 else 0.0
    return math.hypot(sx + t * vx, sy + t * vy) <= dthr and 0.0 <= tm <= tthr


@nb.njit(cache=True)
def _v_violation(sz, vz, zthr, tcoa):
    if abs(sz) <= zthr:
        return True
    if almost_equals(vz, 0.0):
        return False
    return sz * vz <= 0.0 and -sz / vz <= tcoa


@nb.njit(cache=True)
def _wcv_interval(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T):
    """(time_in, time_out) of the loss within [B, T]; empty is (T, B)."""
    # vertical
    if almost_equals(vz, 0.0):
        if abs(sz) <= zthr:
            v_in, v_out = B, T
        else:
            return T, B
    else:
        act_h = max(zthr, abs(vz) * tcoa)
        sign = 1.0 if vz >= 0.0 else -1.0
        t_entry = (-sign * act_h - sz) / vz
        t_exit = (sign * zthr - sz) / vz
        if T < t_entry or t_exit < B:
            return T, B
        v_in, v_out = max(B, t_entry), min(T, t_exit)
    if v_in > v_out:
        return T, B
    stx, sty = sx + v_in * vx, sy + v_in * vy
    if almost_equals(v_in, v_out):
        if _h_violation(stx, sty, vx, vy, dthr, tthr):
            return v_in, v_out
        return T, B
    # horizontal within [0, v_out - v_in] from the vertical entry
    Th = v_out - v_in
    sqs = stx * stx + sty * sty
    sdotv = stx * vx + sty * vy
    sq_d = dthr * dthr
    a = vx * vx + vy * vy
    cross = stx * vy - sty * vx
    delta = sq_d * a - cross * cross
    t_exit_h = (-sdotv + math.sqrt(delta)) / a if (delta >= 0.0 and a != 0.0) else math.nan
    if almost_equals(a, 0.0) and sqs <= sq_d:
        return v_in, v_in + Th
    if sqs <= sq_d:
        return v_in, v_in + min(Th, t_exit_h)
    b = 2.0 * sdotv + tthr * a
    c = sqs + tthr * sdotv - sq_d
    discr = b * b - 4.0 * a * c
    if sdotv < 0.0 and discr >= 0.0 and delta >= 0.0:
        t_ent = (-b - math.sqrt(max(discr, 0.0))) / (2.0 * a) if a != 0.0 else math.inf
        if t_ent <= Th:
            return v_in + max(0.0, t_ent), v_in + min(Th, t_exit_h)
    return T, B


@nb.njit(cache=True)
def _nan_min(a, b):
    """numpy's minimum: NaN when either is NaN."""
    return math.nan if (math.isnan(a) or math.isnan(b)) else min(a, b)


@nb.njit(cache=True)
def _v_interval(B, T, sz, vz, zthr, tcoa):
    """Vertical (WCV_TCOA) loss interval within [B, T]; empty is (T, B)
    (models.air.wellclear.dwc.vertical_interval)."""
    if almost_equals(vz, 0.0):
        return (B, T) if abs(sz) <= zthr else (T, B)
    act_h = max(zthr, abs(vz) * tcoa)
    sign = 1.0 if vz >= 0.0 else -1.0
    t_entry = (-sign * act_h - sz) / vz
    t_exit = (sign * zthr - sz) / vz
    if T < t_entry or t_exit < B:
        return T, B
    return max(B, t_entry), min(T, t_exit)


@nb.njit(cache=True)
def _h_interval(T, sx, sy, vx, vy, dthr, tthr):
    """Horizontal (WCV_TAUMOD) loss interval within [0, T]; empty is (T, 0)
    (models.air.wellclear.dwc.horizontal_interval)."""
    sqs = sx * sx + sy * sy
    sdotv = sx * vx + sy * vy
    sq_d = dthr * dthr
    a = vx * vx + vy * vy
    cross = sx * vy - sy * vx
    delta = sq_d * a - cross * cross
    t_exit = ((-sdotv + math.sqrt(delta)) / a if a != 0.0 else math.nan) if delta >= 0.0 else math.nan
    if sqs <= sq_d:
        return (0.0, T) if almost_equals(a, 0.0) else (0.0, _nan_min(T, t_exit))
    b = 2.0 * sdotv + tthr * a
    c = sqs + tthr * sdotv - sq_d
    discr = b * b - 4.0 * a * c
    if sdotv < 0.0 and discr >= 0.0 and delta >= 0.0:
        t_entry = (-b - math.sqrt(max(discr, 0.0))) / (2.0 * a) if a != 0.0 else math.inf
        if t_entry <= T:
            return max(0.0, t_entry), _nan_min(T, t_exit)
    return T, 0.0


# --------------------------------------------------------------------------
# the loss interval of many rows, with the numpy model's semantics bit for bit
# (models.air.wellclear.dwc.loss_interval_numpy: NaN-propagating minimum and maximum, DAIDALUS'
# almost_equals on the doubles' bit patterns, numpy's division rules)

_INT64_MIN = -(2**63)


@nb.njit(cache=True)
def _ordered(x, fb, ib):
    fb[0] = x
    i = ib[0]
    return _INT64_MIN - i if i < 0 else i


@nb.njit(cache=True)
def _almost13(a, b, fb, ib):
    """models.air.wellclear.ulps.almost_equals (PRECISION13, near-zero rule) on two doubles."""
    if a == b:
        return True
    if (a == 0.0 or b == 0.0) and abs(a) < 1e-13 and abs(b) < 1e-13:
        return True
    if not (math.isfinite(a) and math.isfinite(b)):
        return False
    d = abs(_ordered(a, fb, ib) - _ordered(b, fb, ib))
    return d >= 0 and d <= 16348


@nb.njit(cache=True)
def _nan_max(a, b):
    """numpy's maximum: NaN when either is NaN."""
    return math.nan if (math.isnan(a) or math.isnan(b)) else max(a, b)


@nb.njit(cache=True, error_model="numpy")
def _h_violation_np(sx, sy, vx, vy, dthr, tthr):
    inside = math.hypot(sx, sy) <= dthr
    sdotv = sx * vx + sy * vy
    tm = (dthr * dthr - (sx * sx + sy * sy)) / sdotv if sdotv < 0.0 else -1.0
    vv = vx * vx + vy * vy
    t = -(sx * vx + sy * vy) / vv if vv != 0.0 else 0.0
    hmd = math.hypot(sx + t * vx, sy + t * vy)
    return inside or (hmd <= dthr and tm >= 0.0 and tm <= tthr)


@nb.njit(cache=True, error_model="numpy")
def _h_interval_np(T, sx, sy, vx, vy, dthr, tthr, fb, ib):
    sqs = sx * sx + sy * sy
    sdotv = sx * vx + sy * vy
    sq_d = dthr * dthr
    a = vx * vx + vy * vy
    b = 2.0 * sdotv + tthr * a
    c = sqs + tthr * sdotv - sq_d
    cross = sx * vy - sy * vx
    delta = dthr * dthr * a - cross * cross
    root = math.sqrt(_nan_max(delta, 0.0))
    t_exit = (-sdotv + root) / a if (delta >= 0.0 and a != 0.0) else math.nan
    static_inside = _almost13(a, 0.0, fb, ib) and sqs <= sq_d
    inside_now = (not static_inside) and sqs <= sq_d
    discr = b * b - 4.0 * a * c
    approaching = (not static_inside) and (not inside_now) and sdotv < 0.0 and discr >= 0.0
    t_entry = (-b - math.sqrt(_nan_max(discr, 0.0))) / (2.0 * a) if 2.0 * a != 0.0 else math.inf
    entering = approaching and (sq_d * a - cross * cross) >= 0.0 and t_entry <= T
    time_in, time_out = T, 0.0
    if static_inside or inside_now:
        time_in = 0.0
    if static_inside:
        time_out = T
    if inside_now:
        time_out = _nan_min(T, t_exit)
    if entering:
        time_in = _nan_max(0.0, t_entry)
        time_out = _nan_min(T, t_exit)
    return time_in, time_out


@nb.njit(cache=True, error_model="numpy")
def _loss_row(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T, fb, ib):
    if _almost13(vz, 0.0, fb, ib):
        v_in, v_out = (B, T) if abs(sz) <= zthr else (T, B)
    else:
        act_h = _nan_max(zthr, abs(vz) * tcoa)
        sign = 1.0 if vz >= 0.0 else -1.0
        t_entry = (-sign * act_h - sz) / vz
        t_exit = (sign * zthr - sz) / vz
        if (T < t_entry) or (t_exit < B):
            v_in, v_out = T, B
        else:
            v_in, v_out = _nan_max(B, t_entry), _nan_min(T, t_exit)
    if v_in > v_out:
        return T, B
    stx, sty = sx + v_in * vx, sy + v_in * vy
    if _almost13(v_in, v_out, fb, ib):
        if _h_violation_np(stx, sty, vx, vy, dthr, tthr):
            return v_in, v_out
        return T, B
    h_in, h_out = _h_interval_np(v_out - v_in, stx, sty, vx, vy, dthr, tthr, fb, ib)
    return h_in + v_in, h_out + v_in


@nb.njit(cache=True, error_model="numpy")
def loss_intervals(sx, sy, sz, vx, vy, vz, dthr, zthr, tthr, tcoa, B, T):
    """(time_in, time_out, conflict) of every row, as :func:`models.air.wellclear.dwc.loss_interval_numpy`
    computes them (1-D float64 arrays of one length; the volume's four thresholds).

    Parameters
    ----------
    sx, sy, sz, vx, vy, vz : numpy.ndarray
        (n,) the relative positions (m) and velocities (m/s), own - intruder.
    dthr, zthr, tthr, tcoa : float
        The volume's thresholds (m, m, s, s).
    B, T : numpy.ndarray
        (n,) each row's window (s from now).

    Returns
    -------
    time_in, time_out : numpy.ndarray
        (n,) entry and exit times (s).
    conflict : numpy.ndarray
        (n,) bool.
    """
    n = sx.shape[0]
    fb = np.empty(1)
    ib = fb.view(np.int64)
    t_in, t_out = np.empty(n), np.empty(n)
    conflict = np.empty(n, np.bool_)
    for k in range(n):
        a, b = _loss_row(sx[k], sy[k], sz[k], vx[k], vy[k], vz[k], dthr, zthr, tthr, tcoa, B[k], T[k], fb, ib)
        t_in[k], t_out[k] = a, b
        conflict[k] = a < b and not _almost13(a, b, fb, ib)
    return t_in, t_out, conflict
