"""The thesis' conflict alert (CA) and its continuous-time form.

Sampled form (thesis, HiTL): predict s(t + dt) = s(t) + v dt, sample the
next ``horizon`` seconds every ``sample`` seconds (t = 0, sample, ...,
horizon) and alarm if any sample is within R horizontally and H vertically.

Continuous form (the criterion of BlueSky's state-based detection): the
straight-line pair is inside the cylinder (R, H) at some t in [0, T].  With
relative state s, v the horizontal window solves |s_h + v_h t|^2 <= R^2,
the vertical window |s_z + v_z t| <= H; a conflict is their overlap inside
[0, T].  Optional k_h, k_v widen the cylinder by k_h |v_h| and k_v |v_z|
(used as a necessary prefilter for the DWC volume).
"""

from __future__ import annotations

import numpy as np


def cylinder_interval(s, v, R, H, T, kh=0.0, kv=0.0):
    """(t_in, t_out, conflict) of the straight-line pair in the (R, H) cylinder.

    Parameters
    ----------
    s, v : tuple of array_like
        Relative position (m) and velocity (m/s), own - intruder.
    R, H : float
        The cylinder's radius and half height (m).
    T : float
        The horizon searched (s).
    kh, kv : float
        Growth of the radius with the horizontal closure speed and of the half height with the
        vertical one (s): R + kh |v_h|, H + kv |v_z|.

    Returns
    -------
    tuple of numpy.ndarray
        The entry and exit times within [0, T] (s; inf / -inf without a conflict) and the conflict flag.
    """
    sx, sy, sz = (np.asarray(c, float) for c in s)
    vx, vy, vz = (np.asarray(c, float) for c in v)
    vh2 = vx * vx + vy * vy
    rh = R + kh * np.sqrt(vh2)
    hz = H + kv * np.abs(vz)
    level = vz == 0.0
    vz_safe = np.where(level, 1.0, vz)
    ta = (-hz - sz) / vz_safe
    tb = (hz - sz) / vz_safe
    v_ok = ~level | (np.abs(sz) <= hz)
    tv1 = np.where(level, -np.inf, np.minimum(ta, tb))
    tv2 = np.where(level, np.inf, np.maximum(ta, tb))
    c = sx * sx + sy * sy - rh * rh
    b = sx * vx + sy * vy
    still = vh2 == 0.0
    disc = b * b - vh2 * c
    root = np.sqrt(np.maximum(disc, 0.0))
    den = np.where(still, 1.0, vh2)
    th1 = np.where(still, -np.inf, (-b - root) / den)
    th2 = np.where(still, np.inf, (-b + root) / den)
    h_ok = np.where(still, c <= 0.0, disc >= 0.0)
    t_in = np.maximum(0.0, np.maximum(th1, tv1))
    t_out = np.minimum(T, np.minimum(th2, tv2))
    conflict = v_ok & h_ok & (t_in <= t_out)
    return np.where(conflict, t_in, np.inf), np.where(conflict, t_out, -np.inf), conflict


def sampled_alert(s, v, R, H, horizon, sample):
    """Thesis CA: True where any sample t = 0, sample, ..., horizon is inside (R, H).

    Parameters
    ----------
    s, v : tuple of array_like
        Relative position (m) and velocity (m/s), own - intruder.
    R, H : float
        The cylinder's radius and half height (m).
    horizon, sample : float
        The look-ahead and the step of its samples (s).

    Returns
    -------
    numpy.ndarray
        bool: some sample of the straight-line relative track is inside the cylinder.
    """
    sx, sy, sz = (np.asarray(c, float)[..., None] for c in s)
    vx, vy, vz = (np.asarray(c, float)[..., None] for c in v)
    t = np.arange(0.0, horizon + 1e-9, sample)
    inside = (np.hypot(sx + vx * t, sy + vy * t) <= R) & (np.abs(sz + vz * t) <= H)
    return inside.any(axis=-1)
