"""Ballistic descent of a small UAV with quadratic drag (la Cour-Harbo 2020).

Drag constant c = rho A Cd / 2, terminal speed Gamma = sqrt(m g / c).  Axes:
x horizontal along the air-relative velocity, y vertical *down* (a negative
initial vertical speed is a climb).  Two models:

``closed_form`` - the semi-decoupled closed form of la Cour-Harbo
("Ground impact probability distribution for small unmanned aircraft in
ballistic descent", 2020), as the casex toolbox evaluates it:

* climb to the top point (v_y0 < 0):  t_top = (Gamma/g) atan(-v_y0/Gamma),
  rise  y_top = (m/c) * 1/2 ln(1 + v_y0^2/Gamma^2);
* vertical fall from the top, from rest or with v_y0 > 0:
  v_y(t) = Gamma tanh(g t/Gamma + H),  H = atanh(v/Gamma),
  drop time  t_d = (Gamma/g) (acosh(exp(c h'/m + G)) - H),
  G = -1/2 ln(1 - v^2/Gamma^2), h' = h + y_top;
* horizontal, while v_x dominates:  v_x(t) = v_x0 / (1 + t v_x0 c/m),
  x(t) = (m/c) ln(1 + v_x0 c t / m);
* after the crossing time t_c (continued-fraction approximation of v_x = v_y)
  the horizontal drag uses v_y:  v_x = v_xc e^G / cosh(g t/Gamma + H),
  x = v_xc e^G (Gamma/g) (atan(sinh(g t/Gamma + H)) - asin(v_yc/Gamma)).

``ode`` - the fully coupled model m dv/dt = m g e_y - c |v| v, integrated
numerically (scipy ``solve_ivp``, DOP853, ground-hit event) row by row, or
by a vectorised fixed-step RK4 for Monte Carlo batches.  It differs from the
closed form by a few per cent (up to about 7 % in distance and time).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

G = 9.81  # m/s^2, the value casex uses
RHO = 1.225  # kg/m^3


@dataclass(frozen=True)
class Impact:
    """Descent outcome per sample (arrays): distance along the air-relative
    heading, fall time, impact speed and angle (from horizontal), and the
    impact velocity components (horizontal, vertical down)."""

    distance: np.ndarray
    time: np.ndarray
    speed: np.ndarray
    angle: np.ndarray
    vx: np.ndarray
    vy: np.ndarray


def drag_constant(area, cd, rho=RHO):
    """c = rho A C_d / 2, the drag force per squared speed.

    Parameters
    ----------
    area, cd : array_like
        The frontal area (m^2) and the drag coefficient.
    rho : float
        The air density (kg/m^3).

    Returns
    -------
    numpy.ndarray
        c (kg/m).
    """
    return 0.5 * rho * np.asarray(area, float) * np.asarray(cd, float)


def terminal_speed(mass, area, cd, rho=RHO, g=G):
    """Gamma = sqrt(m g / c), the speed at which drag balances weight.

    Parameters
    ----------
    mass, area, cd : array_like
        Mass (kg), frontal area (m^2), drag coefficient.
    rho, g : float
        Air density (kg/m^3) and gravity (m/s^2).

    Returns
    -------
    numpy.ndarray
        The terminal speed (m/s).
    """
    return np.sqrt(np.asarray(mass, float) * g / drag_constant(area, cd, rho))


def closed_form(mass, area, cd, height, vx, vy_down, rho=RHO, g=G) -> Impact:
    """la Cour-Harbo's closed form, vectorised; requires v_x0 >= v_y0 >= -Gamma.

    Parameters
    ----------
    mass, area, cd : array_like
        The vehicle's mass (kg), frontal area (m^2) and drag coefficient.
    height : array_like
        The height of the failure above the ground (m).
    vx, vy_down : array_like
        The horizontal and the downward vertical speed at the failure (m/s).
    rho : float
        The air density (kg/m^3).
    g : float
        Gravity (m/s^2).

    Returns
    -------
    Impact
        Distance along the heading (m), fall time (s), impact speed (m/s) and angle (rad from the
        horizontal), and the impact velocity components.
    """
    m = np.asarray(mass, float)
    c = drag_constant(area, cd, rho)
    gam = np.sqrt(m * g / c)
    h = np.asarray(height, float)
    vx0 = np.asarray(vx, float)
    vy0 = np.minimum(np.asarray(vy_down, float), 0.999 * gam)
    k = m / c  # drag length scale, m

    down = np.maximum(vy0, 0.0)  # initial speed of the fall phase
    up = np.minimum(vy0, 0.0)  # initial climb (negative)
    H = np.arctanh(down / gam)
    Gd = -0.5 * np.log1p(-((down / gam) ** 2))

    def vx_drag(t, v0):
        return v0 / (1.0 + t * v0 / k)

    def x_drag(t, v0):
        return k * np.log1p(v0 * t / k)

    t_top = -(gam / g) * np.arctan(up / gam)
    rise = k * 0.5 * np.log1p((up / gam) ** 2)
    t_drop = (gam / g) * (np.arccosh(np.exp((h + rise) / k + Gd)) - H)
    t_imp = t_top + t_drop

    # crossing time of v_x and v_y (continued-fraction approximation)
    a = g * t_top - gam * H
    t_c = k * (a + vx0 * (1.0 + (H - g * t_top / gam) ** 2)) / (k * g + vx0 * a)
    t_c = np.where(t_c < 0, np.inf, t_c)

    x1 = x_drag(t_top, vx0)
    x2 = x_drag(np.minimum(t_imp, t_c) - t_top, vx_drag(t_top, vx0))
    with np.errstate(invalid="ignore", over="ignore"):
        vxc = vx_drag(t_c, vx0)
        vyc = np.minimum(0.999 * gam, gam * np.tanh(g * (t_c - t_top) / gam + H))
        Hc = np.arctanh(vyc / gam)
        Gc = -0.5 * np.log1p(-((vyc / gam) ** 2))
        after = np.maximum(0.0, t_imp - t_c)
        x3 = vxc * np.exp(Gc) * (gam / g) * (np.arctan(np.sinh(g * after / gam + Hc)) - np.arcsin(vyc / gam))
        x3 = np.where(np.isfinite(t_c), x3, 0.0)
        vx_late = vxc * np.exp(Gc) / np.cosh(g * (t_imp - t_c) / gam + Hc)
    vx_imp = np.where(t_imp > t_c, vx_late, vx_drag(t_imp, vx0))
    vy_imp = gam * np.tanh(g * (t_imp - t_top) / gam + H)
    return Impact(
        distance=x1 + x2 + x3,
        time=t_imp,
        speed=np.hypot(vx_imp, vy_imp),
        angle=np.arctan2(vy_imp, vx_imp),
        vx=vx_imp,
        vy=vy_imp,
    )


def _ode_rhs(k):
    def rhs(_t, s):
        _, _, u, w = s
        sp = np.hypot(u, w)
        return [u, w, -sp * u / k, G - sp * w / k]

    return rhs


def ode_single(mass, area, cd, height, vx, vy_down, rho=RHO, rtol=1e-11, atol=1e-11):
    """One coupled-ODE descent (scipy DOP853 with a ground event).

    Parameters
    ----------
    mass, area, cd, height, vx, vy_down : float
        As :func:`closed_form`, one sample.
    rho : float
        Air density (kg/m^3).
    rtol, atol : float
        The integrator's tolerances.

    Returns
    -------
    tuple of float
        Distance (m), fall time (s), horizontal and vertical impact speed (m/s).
    """
    from scipy.integrate import solve_ivp  # lazy: start-up (scipy about 0.3 s to import), only this path needs it

    k = mass / drag_constant(area, cd, rho)

    def ground(_t, s):
        return s[1] - height

    ground.terminal = True
    ground.direction = 1
    sol = solve_ivp(
        _ode_rhs(k),
        (0.0, 1e4),
        [0.0, 0.0, vx, vy_down],
        method="DOP853",
        events=ground,
        rtol=rtol,
        atol=atol,
        dense_output=False,
    )
    t = sol.t_events[0][0]
    x, _, u, w = sol.y_events[0][0]
    return x, t, u, w


def ode(mass, area, cd, height, vx, vy_down, rho=RHO) -> Impact:
    """Coupled-ODE descent for every row (row-wise adaptive integration).

    Parameters
    ----------
    mass, area, cd : array_like
        The vehicle's mass (kg), frontal area (m^2) and drag coefficient.
    height : array_like
        The height of the failure above the ground (m).
    vx, vy_down : array_like
        The horizontal and the downward vertical speed at the failure (m/s).
    rho : float
        The air density (kg/m^3).

    Returns
    -------
    Impact
        As :func:`closed_form`, from the integrated descent.
    """
    rows = np.broadcast_arrays(*(np.asarray(a, float) for a in (mass, area, cd, height, vx, vy_down)))
    out = np.array([ode_single(*r, rho=rho) for r in zip(*(a.ravel() for a in rows))]).reshape(-1, 4)
    x, t, u, w = out.T
    return Impact(distance=x, time=t, speed=np.hypot(u, w), angle=np.arctan2(w, u), vx=u, vy=w)


def ode_batch(mass, area, cd, height, vx, vy_down, rho=RHO, dt=0.01) -> Impact:
    """Coupled-ODE descent for a Monte Carlo batch: vectorised RK4 with a
    fixed step; the ground crossing is found by cubic Hermite interpolation
    within the last step.

    Parameters
    ----------
    mass, area, cd : array_like
        The vehicle's mass (kg), frontal area (m^2) and drag coefficient.
    height : array_like
        The height of the failure above the ground (m).
    vx, vy_down : array_like
        The horizontal and the downward vertical speed at the failure (m/s).
    rho : float
        The air density (kg/m^3).
    dt : float
        The integration step (s).

    Returns
    -------
    Impact
        As :func:`closed_form`, one row per sample.
    """
    k = np.broadcast_to(np.asarray(mass, float) / drag_constant(area, cd, rho), np.shape(vx)).astype(float)
    h = np.broadcast_to(np.asarray(height, float), np.shape(vx)).astype(float)
    s = np.stack(
        [
            np.zeros_like(h),
            np.zeros_like(h),
            np.asarray(vx, float) * np.ones_like(h),
            np.asarray(vy_down, float) * np.ones_like(h),
        ]
    )
    res = {n: np.full(h.shape, np.nan) for n in ("x", "t", "u", "w")}
    live = np.ones(h.shape, bool)
    t = 0.0

    def f(st, kk):
        sp = np.hypot(st[2], st[3])
        return np.stack([st[2], st[3], -sp * st[2] / kk, G - sp * st[3] / kk])

    while live.any():
        idx = np.flatnonzero(live)
        st, kk = s[:, idx], k[idx]
        k1 = f(st, kk)
        k2 = f(st + 0.5 * dt * k1, kk)
        k3 = f(st + 0.5 * dt * k2, kk)
        k4 = f(st + dt * k3, kk)
        new = st + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        hit = new[1] >= h[idx]
        if hit.any():
            a, b = st[:, hit], new[:, hit]
            # Hermite root of y(t) - h on the step, by bisection on the cubic
            y0, y1, v0, v1 = a[1], b[1], a[3], b[3]
            lo, hi = np.zeros(len(y0)), np.ones(len(y0))
            target = h[idx][hit]
            for _ in range(40):
                mid = 0.5 * (lo + hi)
                s_ = mid
                h00, h10 = 2 * s_**3 - 3 * s_**2 + 1, s_**3 - 2 * s_**2 + s_
                h01, h11 = -2 * s_**3 + 3 * s_**2, s_**3 - s_**2
                y = h00 * y0 + h10 * dt * v0 + h01 * y1 + h11 * dt * v1
                above = y < target
                lo, hi = np.where(above, mid, lo), np.where(above, hi, mid)
            frac = 0.5 * (lo + hi)
            j = idx[hit]
            res["t"][j] = t + frac * dt
            res["x"][j] = a[0] + frac * (b[0] - a[0])
            res["u"][j] = a[2] + frac * (b[2] - a[2])
            res["w"][j] = a[3] + frac * (b[3] - a[3])
            live[j] = False
        s[:, idx] = new
        t += dt
    return Impact(
        distance=res["x"],
        time=res["t"],
        speed=np.hypot(res["u"], res["w"]),
        angle=np.arctan2(res["w"], res["u"]),
        vx=res["u"],
        vy=res["w"],
    )
