"""Ownship manoeuvre trajectories used by the band search (DAIDALUS kinematics), compiled.

Each function takes one ownship state ``own = (x, y, z, vx, vy, vz)`` (SI, local
East-North-Up, float array) and an array of times ``t`` (s) and returns positions and
velocities, shape ``(len(t), 3)``, of the manoeuvre begun at ``t = 0``:

* :func:`turn` -- constant-rate turn (rate omega, radius R = gs/omega), vertical
  speed kept.  Track psi(t) = psi0 + d omega t (compass, clockwise positive),
  x(t) = x0 + d R (cos psi0 - cos psi(t)),  y(t) = y0 + d R (sin psi(t) - sin psi0).
* :func:`gs_accel` -- constant ground-speed acceleration d a along the track:
  distance gs0 t + d a t^2/2.
* :func:`vs_accel` -- constant vertical acceleration d a: z0 + vz0 t + d a t^2/2.
* :func:`level_out` -- climb/descent to a target altitude: accelerate with
  +-a to the climb rate, hold it, decelerate to level (the three phase ends come
  from :func:`level_out_times`); :func:`alt_samples` gives the band loops every altitude
  target's level-out sampled at whole seconds.

d = +1 is right / faster / up, d = -1 left / slower / down.  Source: NASA
DAIDALUS v2 ``Kinematics`` (turn, gsAccel, vsAccel, vsLevelOut), re-derived.

The band search evaluates these for every candidate of every step, on a few
hundred samples at a time, so they are scalar loops compiled by numba
(``error_model="numpy"``: a division by zero gives inf / NaN as in numpy).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

_JIT = dict(cache=True, error_model="numpy")
TWO_PI = 2.0 * math.pi


@nb.njit(**_JIT)
def _track(vx, vy):
    return math.atan2(vx, vy) % TWO_PI


def track_of(own) -> float:
    """Compass track in [0, 2 pi) of the horizontal velocity.

    Parameters
    ----------
    own : numpy.ndarray
        The ownship's state (6,): x, y, z (m), vx, vy, vz (m/s).

    Returns
    -------
    float
        The track (rad, clockwise from north).
    """
    return math.atan2(own[3], own[4]) % TWO_PI


@nb.njit(**_JIT)
def turn(own, t, omega, d):
    """Turn at rate omega (rad/s) to the right (d=+1) or left (d=-1).

    Parameters
    ----------
    own : numpy.ndarray
        The ownship's state (6,): x, y, z (m), vx, vy, vz (m/s).
    t : numpy.ndarray
        float (n,): times from the start of the turn (s).
    omega : float
        The turn rate (rad/s); 0 (or no ground speed): straight on.
    d : float
        +1 right, -1 left.

    Returns
    -------
    tuple of numpy.ndarray
        Positions (n, 3) (m) and velocities (n, 3) (m/s) at the times ``t``.
    """
    n = t.shape[0]
    pos, vel = np.empty((n, 3)), np.empty((n, 3))
    gs = math.hypot(own[3], own[4])
    psi0 = _track(own[3], own[4])
    straight = gs == 0.0 or omega == 0.0
    r = 0.0 if straight else gs / omega
    for k in range(n):
        psi = psi0 + d * omega * t[k]
        if straight:
            pos[k, 0], pos[k, 1] = own[0], own[1]
        else:
            pos[k, 0] = own[0] + d * r * (math.cos(psi0) - math.cos(psi))
            pos[k, 1] = own[1] + d * r * (math.sin(psi) - math.sin(psi0))
        pos[k, 2] = own[2] + own[5] * t[k]
        vel[k, 0], vel[k, 1], vel[k, 2] = gs * math.sin(psi), gs * math.cos(psi), own[5]
    return pos, vel


@nb.njit(**_JIT)
def gs_accel(own, t, accel, d):
    """Ground-speed change at d*accel (m/s^2) along the current track.

    Parameters
    ----------
    own : numpy.ndarray
        The ownship's state (6,): x, y, z (m), vx, vy, vz (m/s).
    t : numpy.ndarray
        float (n,): times (s).
    accel : float
        The acceleration's magnitude (m/s^2).
    d : float
        +1 faster, -1 slower.

    Returns
    -------
    tuple of numpy.ndarray
        Positions (n, 3) (m) and velocities (n, 3) (m/s) at the times ``t``.
    """
    n = t.shape[0]
    pos, vel = np.empty((n, 3)), np.empty((n, 3))
    gs = math.hypot(own[3], own[4])
    psi = _track(own[3], own[4])
    sp, cp = math.sin(psi), math.cos(psi)
    for k in range(n):
        tk = t[k]
        dist = gs * tk + 0.5 * d * accel * tk * tk
        ngs = gs + d * accel * tk
        pos[k, 0], pos[k, 1], pos[k, 2] = own[0] + dist * sp, own[1] + dist * cp, own[2] + own[5] * tk
        vel[k, 0], vel[k, 1], vel[k, 2] = ngs * sp, ngs * cp, own[5]
    return pos, vel


@nb.njit(**_JIT)
def vs_accel(own, t, accel, d):
    """Vertical-speed change at d*accel (m/s^2); horizontal motion unchanged.

    Parameters
    ----------
    own : numpy.ndarray
        The ownship's state (6,): x, y, z (m), vx, vy, vz (m/s).
    t : numpy.ndarray
        float (n,): times (s).
    accel : float
        The vertical acceleration's magnitude (m/s^2).
    d : float
        +1 up, -1 down.

    Returns
    -------
    tuple of numpy.ndarray
        Positions (n, 3) (m) and velocities (n, 3) (m/s) at the times ``t``.
    """
    n = t.shape[0]
    pos, vel = np.empty((n, 3)), np.empty((n, 3))
    for k in range(n):
        tk = t[k]
        pos[k, 0], pos[k, 1] = own[0] + own[3] * tk, own[1] + own[4] * tk
        pos[k, 2] = own[2] + own[5] * tk + 0.5 * d * accel * tk * tk
        vel[k, 0], vel[k, 1], vel[k, 2] = own[3], own[4], own[5] + d * accel * tk
    return pos, vel


@nb.njit(**_JIT)
def _root(a, b, c, eps):
    """Root (-b + eps sqrt(b^2 - 4ac)) / 2a, NaN without a real root; linear when a = 0."""
    if a == 0.0:
        return math.nan if b == 0.0 else -c / b
    disc = b * b - 4.0 * a * c
    return (-b + eps * math.sqrt(max(disc, 0.0))) / (2.0 * a) if disc >= 0.0 else math.nan


@nb.njit(**_JIT)
def _times_base(z0, vz0, rate, target, a_up, a_dn):
    """Phase ends (t1, t2, t3) and accelerations (a1, a2) moving towards the target."""
    up = target >= z0
    rate = (1.0 if up else -1.0) * max(abs(rate), abs(vz0))  # a faster current rate is kept
    s = target - z0
    a1 = a_up if rate >= vz0 else a_dn
    a2 = a_dn if up else a_up
    t1 = (rate - vz0) / a1
    s1 = vz0 * t1 + 0.5 * a1 * t1 * t1
    s3 = -rate * rate / (2.0 * a2)  # distance to level off from the climb rate
    if abs(s) >= abs(s1 + s3):
        t2 = t1 + (s - s1 - s3) / (1.0 if rate == 0.0 else rate)
        return t1, t2, t2 - rate / a2, a1, a2
    # no constant-rate phase: switch accelerations at the root of the distance equation
    aa = 0.5 * a1 * (1.0 - a1 / a2)
    bb = vz0 * (1.0 - a1 / a2)
    cc = -vz0 * vz0 / (2.0 * a2) - s
    r1, r2 = _root(aa, bb, cc, 1.0), _root(aa, bb, cc, -1.0)
    if r1 < 0:
        tq = r2
    elif r2 < 0:
        tq = r1
    elif math.isnan(r1) or math.isnan(r2):
        tq = math.nan
    else:
        tq = min(r1, r2)
    return tq, tq, tq - (vz0 + a1 * tq) / a2, a1, a2


@nb.njit(**_JIT)
def level_out_times(z0, vz0, rate, target, accel):
    """Phase ends of level-out manoeuvres to each ``target`` (array) at climb rate ``rate``.

    Returns (t1, t2, t3, a1, a2), arrays like ``target``: end of the first
    acceleration a1, end of the constant-rate phase, end of the deceleration a2
    (then level at the target).  A vertical speed away from the target, or one
    that would overshoot it, is first brought to zero and the manoeuvre starts
    from there.

    Parameters
    ----------
    z0, vz0 : float
        The ownship's altitude (m) and vertical speed (m/s).
    rate : float
        The climb / descent rate (m/s, magnitude; a faster current rate is kept).
    target : numpy.ndarray
        (J,) target altitudes (m).
    accel : float
        The vertical acceleration (m/s^2, magnitude).

    Returns
    -------
    t1, t2, t3, a1, a2 : numpy.ndarray
        (J,) each: the phase ends (s) and the two accelerations (m/s^2, signed); t1 < 0 or NaN when
        the target cannot be levelled at.
    """
    a_up, a_dn = accel, -accel
    n = target.shape[0]
    out = np.empty((5, n))
    zero_v = abs(vz0) < 1e-12
    for j in range(n):
        tg = target[j]
        up = tg >= z0
        toward = up == (vz0 >= 0)
        a2_dir = a_dn if up else a_up  # acceleration that stops motion towards the target
        a1_dir = a_up if up else a_dn
        stop_dist_2 = -vz0 * vz0 / (2.0 * a2_dir)
        if (toward or zero_v) and abs(tg - z0) >= abs(stop_dist_2):
            # moving towards the target (or level) without overshoot
            b, shift = _times_base(z0, vz0, rate, tg, a_up, a_dn), 0.0
        elif toward or zero_v:
            # towards the target but overshooting: stop (a2), then come back
            b, shift = _times_base(z0 + stop_dist_2, 0.0, rate, tg, a_up, a_dn), -vz0 / a2_dir
        else:
            # moving away: stop with a1 (towards the target), then go
            b, shift = _times_base(z0 - vz0 * vz0 / (2.0 * a1_dir), 0.0, rate, tg, a_up, a_dn), -vz0 / a1_dir
        out[0, j], out[1, j], out[2, j] = b[0] + shift, b[1] + shift, b[2] + shift
        out[3, j], out[4, j] = b[3], b[4]
    return out[0], out[1], out[2], out[3], out[4]


@nb.njit(**_JIT)
def level_out(own, t, target, t1, t2, t3, a1, a2):
    """States at times t (shape (J, M)) of level-outs to ``target`` (J,) with phase ends and
    accelerations from :func:`level_out_times` (each (J,)); past t3 the aircraft is level at
    the target.  Horizontal motion is unchanged.  Returns positions and velocities (J, M, 3).

    Parameters
    ----------
    own : numpy.ndarray
        (6,) the ownship's position (m) and velocity (m/s).
    t : numpy.ndarray
        (J, M) sample times (s).
    target, t1, t2, t3, a1, a2 : numpy.ndarray
        (J,) each: the targets (m), phase ends (s) and accelerations (m/s^2) of :func:`level_out_times`.

    Returns
    -------
    pos, vel : numpy.ndarray
        (J, M, 3) each: positions (m) and velocities (m/s).
    """
    J, M = t.shape
    pos, vel = np.empty((J, M, 3)), np.empty((J, M, 3))
    z0, vz0 = own[2], own[5]
    for j in range(J):
        v1 = vz0 + a1[j] * t1[j]
        z1 = z0 + vz0 * t1[j] + 0.5 * a1[j] * t1[j] * t1[j]
        for m in range(M):
            tt = t[j, m]
            if tt <= t1[j]:
                z, vz = z0 + vz0 * tt + 0.5 * a1[j] * tt * tt, vz0 + a1[j] * tt
            elif tt <= t2[j]:
                z, vz = z1 + v1 * (tt - t1[j]), v1
            elif tt <= t3[j]:
                dt = tt - t2[j]
                z, vz = z1 + v1 * (t2[j] - t1[j]) + v1 * dt + 0.5 * a2[j] * dt * dt, v1 + a2[j] * dt
            else:
                z, vz = target[j], 0.0
            pos[j, m, 0], pos[j, m, 1], pos[j, m, 2] = own[0] + own[3] * tt, own[1] + own[4] * tt, z
            vel[j, m, 0], vel[j, m, 1], vel[j, m, 2] = own[3], own[4], vz
    return pos, vel


@nb.njit(cache=True, error_model="numpy")
def alt_samples(own, tgt, rate, accel, lookahead):
    """Level-out phase times, the whole-second samples of both acceleration phases and
    their states, and the state at the start of the constant-rate phase, per target; and
    each target's representative ``rep``.

    A target without a level-out time (t1 < 0 or NaN) is not ``ok``: DAIDALUS jumps to
    the level state; its times are 0.  Target j samples t = 0, 1, ..., floor(t1) (first
    acceleration) and ceil(t2), ..., floor(t3 + 1) (deceleration).

    Targets whose constant-rate phase lasts to the lookahead (t2 >= lookahead) fly, up to
    the lookahead, the same manoeuvre whenever their first phase is the same (bit-equal t1
    and a1): the deceleration samples and the level phase lie beyond the lookahead, where
    no loss is tested, so the band loops test the first such target (``rep[j]``, else j
    itself) and copy its result: the same mask, one test per climb or descent.

    Parameters
    ----------
    own : numpy.ndarray
        (6,) the ownship's position (m) and velocity (m/s).
    tgt : numpy.ndarray
        (J,) target altitudes (m).
    rate, accel : float
        Climb rate (m/s) and vertical acceleration (m/s^2), magnitudes.
    lookahead : float
        The band lookahead (s).

    Returns
    -------
    tuple
        ((t1, t2, t3, a1, a2, ok) per target, sample times ts (J, M), used (J, M), their positions and
        velocities (J, M, 3), the constant-rate phase's start state p1, v1 (J, 3), rep (J,)).
    """
    t1, t2, t3, a1, a2 = level_out_times(own[2], own[5], rate, tgt, accel)
    J = tgt.shape[0]
    ok = t1 >= 0
    t1c, t2c, t3c = np.zeros(J), np.zeros(J), np.zeros(J)
    for j in range(J):
        if ok[j]:
            t1c[j], t2c[j], t3c[j] = t1[j], t2[j], t3[j]
    n_a, c_lo, n_c = np.empty(J, dtype=np.int64), np.empty(J, dtype=np.int64), np.empty(J, dtype=np.int64)
    a_max, c_max = 1, 0
    for j in range(J):
        n_a[j] = np.int64(math.floor(t1c[j])) + 1
        c_lo[j] = np.int64(math.ceil(t2c[j]))
        n_c[j] = max(np.int64(math.floor(t3c[j] + 1.0)) - c_lo[j] + 1, 0)
        a_max, c_max = max(a_max, n_a[j]), max(c_max, n_c[j])
    m = max(a_max + c_max, 1) if J else 1
    ts = np.zeros((J, m))
    used = np.zeros((J, m), dtype=np.bool_)
    for j in range(J):
        for c in range(m):
            if c < n_a[j]:
                ts[j, c], used[j, c] = c, ok[j]
            elif c < n_a[j] + n_c[j]:
                ts[j, c], used[j, c] = c_lo[j] + c - n_a[j], ok[j]
    pos, vel = level_out(own, ts, tgt, t1c, t2c, t3c, a1, a2)
    p1, v1 = level_out(own, t1c.reshape(J, 1), tgt, t1c, t2c, t3c, a1, a2)
    rep = np.arange(J)
    for j in range(J):
        if ok[j] and t2c[j] >= lookahead:
            for i in range(j):
                if rep[i] == i and ok[i] and t2c[i] >= lookahead and t1c[i] == t1c[j] and a1[i] == a1[j]:
                    rep[j] = i
                    break
    return (t1c, t2c, t3c, a1, a2, ok), ts, used, pos, vel, p1[:, 0, :], v1[:, 0, :], rep
