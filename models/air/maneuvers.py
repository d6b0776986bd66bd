"""Ownship manoeuvre trajectories used by the band search (DAIDALUS kinematics).

Each function takes one ownship state ``own = (x, y, z, vx, vy, vz)`` (SI, local
East-North-Up) and an array of times ``t`` (s) and returns positions and
velocities, shape ``(len(t), 3)``, of the manoeuvre begun at ``t = 0``:

* :func:`turn` -- constant-rate turn (rate omega, radius R = gs/omega), vertical
  speed kept.  Track psi(t) = psi0 + d omega t (compass, clockwise positive),
  x(t) = x0 + d R (cos psi0 - cos psi(t)),  y(t) = y0 + d R (sin psi(t) - sin psi0).
* :func:`gs_accel` -- constant ground-speed acceleration d a along the track:
  distance gs0 t + d a t^2/2.
* :func:`vs_accel` -- constant vertical acceleration d a: z0 + vz0 t + d a t^2/2.
* :func:`level_out` -- climb/descent to a target altitude: accelerate with
  +-a to the climb rate, hold it, decelerate to level (the three phase ends come
  from :func:`level_out_times`).

d = +1 is right / faster / up, d = -1 left / slower / down.  Source: NASA
DAIDALUS v2 ``Kinematics`` (turn, gsAccel, vsAccel, vsLevelOut), re-derived.
"""
from __future__ import annotations

import math

import numpy as np


def _stack(x, y, z, vx, vy, vz):
    return np.stack([x, y, z], axis=-1), np.stack([vx, vy, vz], axis=-1)


def track_of(own) -> float:
    """Compass track in [0, 2 pi) of the horizontal velocity."""
    return math.atan2(own[3], own[4]) % (2.0 * math.pi)


def turn(own, t, omega: float, d: int):
    """Turn at rate omega (rad/s) to the right (d=+1) or left (d=-1)."""
    t = np.asarray(t, dtype=float)
    gs = math.hypot(own[3], own[4])
    psi0 = track_of(own)
    psi = psi0 + d * omega * t
    if gs == 0.0 or omega == 0.0:
        x = np.full_like(t, own[0])
        y = np.full_like(t, own[1])
    else:
        r = gs / omega
        x = own[0] + d * r * (math.cos(psi0) - np.cos(psi))
        y = own[1] + d * r * (np.sin(psi) - math.sin(psi0))
    z = own[2] + own[5] * t
    return _stack(x, y, z, gs * np.sin(psi), gs * np.cos(psi), np.full_like(t, own[5]))


def gs_accel(own, t, accel: float, d: int):
    """Ground-speed change at d*accel (m/s^2) along the current track."""
    t = np.asarray(t, dtype=float)
    gs = math.hypot(own[3], own[4])
    psi = track_of(own)
    dist = gs * t + 0.5 * d * accel * t * t
    ngs = gs + d * accel * t
    return _stack(own[0] + dist * math.sin(psi), own[1] + dist * math.cos(psi), own[2] + own[5] * t,
                  ngs * math.sin(psi), ngs * math.cos(psi), np.full_like(t, own[5]))


def vs_accel(own, t, accel: float, d: int):
    """Vertical-speed change at d*accel (m/s^2); horizontal motion unchanged."""
    t = np.asarray(t, dtype=float)
    return _stack(own[0] + own[3] * t, own[1] + own[4] * t, own[2] + own[5] * t + 0.5 * d * accel * t * t,
                  np.full_like(t, own[3]), np.full_like(t, own[4]), own[5] + d * accel * t)


def _root(a, b, c, eps):
    """Root (-b + eps sqrt(b^2 - 4ac)) / 2a, NaN without a real root; linear when a = 0."""
    disc = b * b - 4.0 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        quad = (-b + eps * np.sqrt(np.maximum(disc, 0.0))) / (2.0 * a)
        lin = -c / b
    out = np.where(a == 0.0, np.where(b == 0.0, np.nan, lin), np.where(disc >= 0.0, quad, np.nan))
    return out


def _times_base(z0, vz0, rate, target, a_up, a_dn):
    """Phase ends (t1, t2, t3) and accelerations (a1, a2) moving towards the target."""
    alt_dir = np.where(target >= z0, 1.0, -1.0)
    rate = alt_dir * np.maximum(abs(rate), np.abs(vz0))  # a faster current rate is kept
    s = target - z0
    a1 = np.where(rate >= vz0, a_up, a_dn)
    a2 = np.where(target >= z0, a_dn, a_up)
    t1 = (rate - vz0) / a1
    s1 = vz0 * t1 + 0.5 * a1 * t1 * t1
    s3 = -rate * rate / (2.0 * a2)  # distance to level off from the climb rate
    full = np.abs(s) >= np.abs(s1 + s3)
    t2 = t1 + (s - s1 - s3) / np.where(rate == 0.0, 1.0, rate)
    t3_full = t2 - rate / a2
    # no constant-rate phase: switch accelerations at the root of the distance equation
    aa = 0.5 * a1 * (1.0 - a1 / a2)
    bb = vz0 * (1.0 - a1 / a2)
    cc = -vz0 * vz0 / (2.0 * a2) - s
    r1, r2 = _root(aa, bb, cc, 1.0), _root(aa, bb, cc, -1.0)
    tq = np.where(r1 < 0, r2, np.where(r2 < 0, r1, np.minimum(r1, r2)))
    t3_short = tq - (vz0 + a1 * tq) / a2
    return (np.where(full, t1, tq), np.where(full, t2, tq), np.where(full, t3_full, t3_short), a1, a2)


def level_out_times(z0: float, vz0: float, rate: float, target, accel: float):
    """Phase ends of a level-out manoeuvre to ``target`` (array) at climb rate ``rate``.

    Returns (t1, t2, t3, a1, a2): end of the first acceleration a1, end of the
    constant-rate phase, end of the deceleration a2 (then level at the target).
    A vertical speed away from the target, or one that would overshoot it, is
    first brought to zero and the manoeuvre starts from there.
    """
    target = np.asarray(target, dtype=float)
    a_up, a_dn = accel, -accel
    zero_v = abs(vz0) < 1e-12
    toward = np.where(target >= z0, 1.0, -1.0) == (1.0 if vz0 >= 0 else -1.0)
    a2_dir = np.where(target >= z0, a_dn, a_up)  # acceleration that stops motion towards the target
    a1_dir = np.where(target >= z0, a_up, a_dn)
    stop_dist_2 = -vz0 * vz0 / (2.0 * a2_dir)
    # case 1: moving towards the target (or level) without overshoot
    c1 = (toward | zero_v) & (np.abs(target - z0) >= np.abs(stop_dist_2))
    # case 1.2: towards the target but overshooting: stop (a2), then come back
    c12 = (toward | zero_v) & ~c1
    # case 2: moving away: stop with a1 (towards the target), then go
    base = _times_base(np.full_like(target, z0), np.full_like(target, vz0), rate, target, a_up, a_dn)
    z_12 = z0 + stop_dist_2
    b12 = _times_base(z_12, np.zeros_like(target), rate, target, a_up, a_dn)
    z_2 = z0 - vz0 * vz0 / (2.0 * a1_dir)
    b2 = _times_base(z_2, np.zeros_like(target), rate, target, a_up, a_dn)
    sh12 = -vz0 / a2_dir
    sh2 = -vz0 / a1_dir
    out = []
    for k in range(3):
        out.append(np.where(c1, base[k], np.where(c12, sh12 + b12[k], sh2 + b2[k])))
    for k in (3, 4):
        out.append(np.where(c1, base[k], np.where(c12, b12[k], b2[k])))
    return tuple(out)


def level_out(own, t, target, times):
    """States at times t (shape (J, M)) of level-outs to ``target`` (J,) with ``times``.

    ``times`` are :func:`level_out_times` (each shape (J,)); past t3 the
    aircraft is level at the target.  Horizontal motion is unchanged.
    """
    t = np.asarray(t, dtype=float)
    t1, t2, t3, a1, a2 = (np.asarray(x, dtype=float)[:, None] for x in times)
    z0, vz0 = own[2], own[5]
    tgt = np.asarray(target, dtype=float)[:, None]
    v1 = vz0 + a1 * t1
    z_a = z0 + vz0 * t + 0.5 * a1 * t * t
    z_b = z0 + vz0 * t1 + 0.5 * a1 * t1 * t1 + v1 * (t - t1)
    dt = t - t2
    z_c = z0 + vz0 * t1 + 0.5 * a1 * t1 * t1 + v1 * (t2 - t1) + v1 * dt + 0.5 * a2 * dt * dt
    z = np.where(t <= t1, z_a, np.where(t <= t2, z_b, np.where(t <= t3, z_c, tgt)))
    vz = np.where(t <= t1, vz0 + a1 * t, np.where(t <= t2, v1, np.where(t <= t3, v1 + a2 * dt, 0.0)))
    shape = np.broadcast(t, tgt).shape
    x = np.broadcast_to(own[0] + own[3] * t, shape)
    y = np.broadcast_to(own[1] + own[4] * t, shape)
    return _stack(x, y, np.broadcast_to(z, shape), np.full(shape, own[3]), np.full(shape, own[4]),
                  np.broadcast_to(vz, shape))
