"""Last-resort collision avoidance of the USV: a sampled escape manoeuvre when the plan runs short.

The NMPC (models.sea.nmpc) looks ``N Ts`` ahead (6 s with the paper's settings) and keeps its
clearance as a soft constraint, so a slow, non-cooperative target can still close inside the safety
radius.  This layer checks every control step, over a longer horizon H, what the NMPC's input would
give and, when that falls short, replaces it by the best of a fan of escape manoeuvres:

* the NMPC's plan (its N states, then straight on at its last velocity) is checked over H against
  every tracked target at constant velocity: its predicted minimum separation ``d_plan``; with
  ``track_sigma_k`` = k > 0 each target's separations count k sigma shorter, sigma the track's
  position standard deviation along its worst axis (a k-sigma bound on the track error), here and
  in the escapes' ranking;
* while ``d_plan >= trigger_m`` the NMPC keeps control; once the layer has taken over it keeps
  control until ``d_plan >= release_m`` (hysteresis: no switching back and forth every step).
  Otherwise candidates are flown with the USV
  model (RK4, step ``dt_s``) over H: hold the heading ``psi_a + dpsi`` (``psi_a`` the heading when
  the layer took over, ``dpsi`` from ``heading_offsets_deg``) with the surge force
  ``f * tau_u_max`` (``f`` from ``surge_fractions``), steered by the heading law
  ``tau_r = clip(k_p (psi_c - psi) - k_d r, +-tau_r_max)``;
* the candidate with the largest ``min(d_min, goal_m)`` wins, ties broken by the smallest turn,
  starboard (``dpsi >= 0``) first (Rule 17(c): no turn to port when it can be helped), then by the
  surge force nearest the current one; it replaces the NMPC's input only if it beats ``d_plan`` by
  ``gain_m``;
* being overtaken: when the target nearest to the plan (the one giving ``d_plan``) lies abaft the
  beam (relative bearing in [112.5, 247.5] deg, the Rule 13 sector) and is faster than the own
  ship, the fan also holds the surge forces of ``overtaken_surge_fractions`` (e.g. full ahead):
  stopping or turning cannot outrun a faster target closing from astern, speeding up can.  Gated,
  because full ahead against a target ahead or abeam (Imazu case 6) runs the own ship into it;
  and ranked after the regular surge forces at equal (capped) separation, so it is taken only
  when nothing else is as safe (else the own ship races the overtaking target alongside and
  away from its goal).

Receding horizon: the check and the choice are made again every control step.  A port turn or a speed change is
allowed here (COLREGs Rule 2(b) / 17(b): the action that best aids to avoid collision), so such
steps are reported as emergency steps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.sea import usv


@dataclass(frozen=True)
class EmergencyParams:
    enabled: bool
    horizon_s: float  # H
    dt_s: float  # prediction step
    trigger_m: float  # the NMPC's plan predicted below this separation starts the layer
    release_m: float  # ... and once started, the layer keeps control until the plan predicts this much
    goal_m: float  # separations above this count as equally safe when candidates are ranked
    gain_m: float  # an escape must beat the NMPC's input by this much to take over
    heading_offsets_deg: tuple  # candidate heading changes (clockwise positive = starboard)
    surge_fractions: tuple  # candidate surge forces, fractions of tau_u_max
    overtaken_surge_fractions: tuple  # ... added while the nearest target overtakes from abaft the beam
    k_p: float  # heading law gains, N m per rad and N m per rad/s
    k_d: float
    tau_u_max: float  # N
    tau_r_max: float  # N m
    track_sigma_k: float  # separations are taken k * (track position sigma) shorter per target (0: not)


@dataclass(frozen=True)
class Decision:
    active: bool  # an escape replaced the NMPC's input
    tau: np.ndarray  # the input to apply
    d_planned: float  # predicted minimum separation with the NMPC's input, m
    d_chosen: float  # ... with the applied input, m
    nearest: int = -1  # the target nearest to the NMPC's plan (index), -1 without targets


def _wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def _closest(x, y, t, targets, per_target=False, margins=None):
    """Minimum over time and targets of the distance from (x, y)(t) (shape (..., T)) to the targets
    at constant velocity (targets (n, 4): x, y, vx, vy at t = 0), less each target's ``margins`` (n,)
    (m; default none); over time only, shape (..., n), with ``per_target``."""
    tg = np.asarray(targets, float).reshape(-1, 4)
    ox = tg[:, 0, None] + tg[:, 2, None] * t  # (n, T)
    oy = tg[:, 1, None] + tg[:, 3, None] * t
    d = np.hypot(x[..., None, :] - ox, y[..., None, :] - oy)  # (..., n, T)
    if margins is not None:
        d = d - np.asarray(margins, float)[:, None]
    return d.min(axis=-1) if per_target else d.min(axis=(-2, -1))


def track_margins(covariances, k: float):
    """Per-target margins k * sigma (m), sigma = sqrt of the largest eigenvalue of each track's
    position covariance (the 2 x 2 block of P (n, 4, 4)): the target is taken that much closer,
    about a k-sigma bound on the track's position error along its worst axis.

    Parameters
    ----------
    covariances : array_like
        float (n, 4, 4): the tracks' covariances of (x, y, vx, vy).
    k : float
        The number of sigmas.

    Returns
    -------
    numpy.ndarray
        float (n,): the margins (m).
    """
    P = np.asarray(covariances, float).reshape(-1, 4, 4)
    a, b, c = P[:, 0, 0], P[:, 0, 1], P[:, 1, 1]
    lam = 0.5 * (a + c) + np.sqrt(0.25 * (a - c) ** 2 + b * b)
    return k * np.sqrt(np.maximum(lam, 0.0))


def planned_separation(plan, ts, targets, e: EmergencyParams, per_target=False, margins=None):
    """Minimum separation (m) over H of the NMPC's plan (states (6, N+1) every ``ts``), continued
    at the velocity of its last state, less the targets' ``margins``; per target (n,) with ``per_target``.

    Parameters
    ----------
    plan : numpy.ndarray
        float (6, N+1): the NMPC's planned states.
    ts : float
        The plan's step (s).
    targets : array_like
        float (n, 4): the targets' x, y (m) and vx, vy (m/s), flown straight.
    e : EmergencyParams
        The layer's horizon and step.
    per_target : bool
        One separation per target instead of the smallest.
    margins : array_like, optional
        float (n,): how much closer each target is taken (m).

    Returns
    -------
    float or numpy.ndarray
        The smallest separation over the horizon (m), or one per target.
    """
    t_plan = ts * np.arange(plan.shape[1])
    t_more = np.arange(t_plan[-1] + e.dt_s, e.horizon_s + 1e-9, e.dt_s)
    x_end, y_end, psi, u, v = plan[0, -1], plan[1, -1], plan[2, -1], plan[3, -1], plan[4, -1]
    vx, vy = u * np.cos(psi) - v * np.sin(psi), u * np.sin(psi) + v * np.cos(psi)
    dt = t_more - t_plan[-1]
    x = np.concatenate([plan[0], x_end + vx * dt])
    y = np.concatenate([plan[1], y_end + vy * dt])
    d = _closest(x, y, np.concatenate([t_plan, t_more]), targets, per_target, margins)
    return d if per_target else float(d)


def overtaken_by(state, target) -> bool:
    """The target (x, y, vx, vy) lies abaft the own ship's beam (relative bearing in [112.5, 247.5]
    deg from the bow, the Rule 13 sector) and is faster over ground than the own ship.

    Parameters
    ----------
    state : array_like
        The own ship's state x, y (m), psi (rad), u, v (m/s), r (rad/s).
    target : array_like
        The target's x, y (m), vx, vy (m/s).

    Returns
    -------
    bool
        The own ship is being overtaken by the target.
    """
    x, y, psi, u, v = state[:5]
    beta = np.degrees(np.arctan2(target[1] - y, target[0] - x) - psi) % 360.0
    return bool(112.5 <= beta <= 247.5 and np.hypot(target[2], target[3]) > np.hypot(u, v))


def escapes(state, anchor, p: usv.USVParams, e: EmergencyParams, surge_fractions=None):
    """The candidate escapes flown over H: x, y (C, T+1), t (T+1,), heading offsets from ``anchor``
    (rad) and surge fractions (C,), from ``surge_fractions`` (default ``e.surge_fractions``).

    Parameters
    ----------
    state : array_like
        The own ship's state (6,).
    anchor : float
        The heading the escape headings are offsets from (rad).
    p : usv.USVParams
        The ship, flown with :func:`models.sea.usv.rk4` and a PD heading controller.
    e : EmergencyParams
        The layer: heading offsets, horizon, step, gains and limits.
    surge_fractions : sequence of float, optional
        The surge forces tried, as fractions of ``e.tau_u_max``.

    Returns
    -------
    tuple of numpy.ndarray
        x, y (C, T+1) (m), t (T+1,) (s), the heading offsets (C,) (rad) and the surge fractions (C,).
    """
    fracs = e.surge_fractions if surge_fractions is None else surge_fractions
    dpsi, frac = (
        a.ravel()
        for a in np.meshgrid(
            np.radians(np.asarray(e.heading_offsets_deg, float)), np.asarray(fracs, float), indexing="ij"
        )
    )
    C = len(dpsi)
    s = np.tile(np.asarray(state, float)[:, None], (1, C))  # (6, C)
    psi_c, tau_u = anchor + dpsi, frac * e.tau_u_max
    steps = int(np.ceil(e.horizon_s / e.dt_s))
    xs, ys = [s[0]], [s[1]]
    for _ in range(steps):
        tau_r = np.clip(e.k_p * _wrap(psi_c - s[2]) - e.k_d * s[5], -e.tau_r_max, e.tau_r_max)
        s = usv.rk4(s, np.vstack([tau_u, tau_r]), p, e.dt_s)
        xs.append(s[0])
        ys.append(s[1])
    return np.array(xs).T, np.array(ys).T, e.dt_s * np.arange(steps + 1), dpsi, frac


def decide(
    state, anchor, plan, ts, tau_nmpc, targets, p: usv.USVParams, e: EmergencyParams, covariances=None
) -> Decision:
    """Keep the NMPC's input or replace it by the best escape (see the module text); ``anchor`` is the
    heading the escape headings are offsets from (the heading when the layer took over), None while
    the NMPC has control.  ``covariances`` (n, 4, 4): the tracks' covariances; every separation is then
    taken ``track_margins(covariances, e.track_sigma_k)`` shorter per target.

    Parameters
    ----------
    state : array_like
        The own ship's state (6,).
    anchor : float or None
        The heading of the take-over (rad), None while the NMPC has control.
    plan : numpy.ndarray
        float (6, N+1): the NMPC's planned states.
    ts : float
        The plan's step (s).
    tau_nmpc : array_like
        The NMPC's input (tau_u N, tau_r N m).
    targets : array_like
        float (n, 4): the targets' tracked x, y, vx, vy (m, m/s).
    p : usv.USVParams
        The ship.
    e : EmergencyParams
        The layer.
    covariances : array_like, optional
        float (n, 4, 4): the tracks' covariances.

    Returns
    -------
    Decision
        Whether the layer acts, the input to apply, the planned and the escape's separation (m) and
        the nearest target's index.
    """
    tau_nmpc = np.asarray(tau_nmpc, float)
    if not e.enabled or len(targets) == 0:
        return Decision(False, tau_nmpc, np.inf, np.inf)
    margins = track_margins(covariances, e.track_sigma_k) if covariances is not None and e.track_sigma_k else None
    per = planned_separation(plan, ts, targets, e, per_target=True, margins=margins)
    d0, near = float(per.min()), int(per.argmin())
    if d0 >= (e.trigger_m if anchor is None else e.release_m):
        return Decision(False, tau_nmpc, d0, d0, near)
    anchor = float(state[2]) if anchor is None else anchor
    fracs = tuple(e.surge_fractions)
    if e.overtaken_surge_fractions and overtaken_by(state, np.asarray(targets, float).reshape(-1, 4)[near]):
        fracs += tuple(f for f in e.overtaken_surge_fractions if f not in fracs)
    x, y, t, dpsi, frac = escapes(state, anchor, p, e, fracs)
    d = _closest(x, y, t, targets, margins=margins)
    score = np.minimum(d, e.goal_m)
    u_now = tau_nmpc[0] / e.tau_u_max
    extra = ~np.isin(frac, np.asarray(e.surge_fractions, float))  # offered only while being overtaken
    best = int(np.lexsort((np.abs(frac - u_now), dpsi < 0, np.abs(dpsi), extra, -np.round(score, 3)))[0])
    if d[best] < d0 + e.gain_m:
        return Decision(False, tau_nmpc, d0, d0, near)
    tau_r = np.clip(e.k_p * _wrap(anchor + dpsi[best] - state[2]) - e.k_d * state[5], -e.tau_r_max, e.tau_r_max)
    return Decision(True, np.array([frac[best] * e.tau_u_max, tau_r]), d0, float(d[best]), near)
