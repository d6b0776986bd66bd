"""Underactuated 3-DOF USV (docs/models.md C; the paper's printed equations corrected).

State [x, y, psi, u, v, r] (x north, y east, psi clockwise from north),
inputs tau_u (surge force, N) and tau_r (yaw moment, N m):

    x'   = u cos psi - v sin psi
    y'   = u sin psi + v cos psi
    psi' = r
    u'   = (m2/m1) v r - (d1/m1) u + tau_u/m1
    v'   = -(m1/m2) u r - (d2/m2) v          (the paper prints +; the standard form has -)
    r'   = ((m1 - m2)/m3) u v - (d3/m3) r + tau_r/m3

The same function serves numpy arrays and CasADi symbols (``lib`` supplies
cos/sin), so the simulator and the NMPC share one model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class USVParams:
    m1: float
    m2: float
    m3: float
    d1: float
    d2: float
    d3: float
    v_coupling_sign: float = -1.0  # sign of (m1/m2) u r in v'; -1 is the standard (corrected) form


def rhs(s, tau, p: USVParams, lib=np):
    """The 3-DOF equations of motion (the module docstring, the paper's printed form corrected).

    Parameters
    ----------
    s : array_like
        The state x, y (m), psi (rad), u, v (m/s), r (rad/s).
    tau : array_like
        The surge force tau_u (N) and the yaw moment tau_r (N m).
    p : USVParams
        The ship's masses and damping.
    lib : module
        ``numpy`` or ``casadi``: the functions the expressions are built with.

    Returns
    -------
    list
        The six state derivatives.
    """
    x, y, psi, u, v, r = (s[k] for k in range(6))
    tu, tr = tau[0], tau[1]
    return [
        u * lib.cos(psi) - v * lib.sin(psi),
        u * lib.sin(psi) + v * lib.cos(psi),
        r,
        (p.m2 / p.m1) * v * r - (p.d1 / p.m1) * u + tu / p.m1,
        p.v_coupling_sign * (p.m1 / p.m2) * u * r - (p.d2 / p.m2) * v,
        ((p.m1 - p.m2) / p.m3) * u * v - (p.d3 / p.m3) * r + tr / p.m3,
    ]


def rk4(s, tau, p: USVParams, dt, lib=np, vstack=np.array):
    """One classical Runge-Kutta step of length dt.

    Parameters
    ----------
    s : array_like
        The state x, y (m), psi (rad), u, v (m/s), r (rad/s).
    tau : array_like
        The surge force tau_u (N) and the yaw moment tau_r (N m).
    p : USVParams
        The ship's masses and damping.
    dt : float
        The step (s).
    lib, vstack : module, callable
        ``numpy`` / ``numpy.array`` or CasADi's, for the NMPC's symbolic model.

    Returns
    -------
    array_like
        The state after dt.
    """

    def f(z):
        return vstack(rhs(z, tau, p, lib))

    k1 = f(s)
    k2 = f(s + dt / 2 * k1)
    k3 = f(s + dt / 2 * k2)
    k4 = f(s + dt * k3)
    return s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def steady_surge_force(u, p: USVParams):
    """tau_u holding surge speed u on a straight course (v = r = 0).

    Parameters
    ----------
    u : float
        The surge speed (m/s).
    p : USVParams
        The ship (its surge damping d1).

    Returns
    -------
    float
        d1 u (N).
    """
    return p.d1 * u
