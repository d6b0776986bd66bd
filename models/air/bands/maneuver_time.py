"""Last time to manoeuvre of each band dimension (DAIDALUS ``last_time_to_maneuver``, re-derived):
the latest time from now at which a manoeuvre of the dimension still avoids the corrective volume of
one intruder, by bisection to 0.5 s on t in [0, time in] -- red when the pair projected to t is in
violation or has no green candidate.  The kinematic dimensions run the compiled bisection of
:mod:`models.air.bands.last_time`; an instantaneous dimension (or an uncompiled solver) the same bisection
pivot by pivot in Python.  :meth:`models.air.bands.solver.BandsSolver.last_time_to_maneuver` calls it for
every dimension."""

from __future__ import annotations

import math

import numpy as np

from models.air.bands import kernels as bk
from models.air.bands import last_time as compiled_search
from models.air.bands.params import BandsParams
from models.air.bands.volumes import WCV, Check

_CODE = {"hdir": compiled_search.HDIR, "hs": compiled_search.HS, "vs": compiled_search.VS}
_NO_TARGETS = np.zeros(0)


def last_time(prm: BandsParams, dim, own, intr, det: WCV, t_in: float, compiled: bool = True) -> float:
    """One dimension's last time to manoeuvre (s) against one intruder whose loss of the corrective
    volume ``det`` starts at ``t_in`` > 0: the compiled search (:mod:`models.air.bands.last_time`) for a
    kinematic dimension, :func:`pivot_search` for an instantaneous one.

    Parameters
    ----------
    prm : BandsParams
        The band ranges and kinematics (SI).
    dim : models.air.bands.dimensions.Dimension
        The band dimension (``hdir``, ``hs``, ``vs``, ``alt``).
    own, intr : array (6,)
        Ownship and intruder states (x, y, z, vx, vy, vz; m, m/s).
    det : WCV
        The corrective volume (one row).
    t_in : float
        The time the loss starts (s).
    compiled : bool
        Use the compiled search where there is one.

    Returns
    -------
    float
        The latest start time (s) that still avoids the volume; -inf when no pivot was green.
    """
    if dim.instantaneous() or not compiled:
        return pivot_search(prm, dim, own, intr, det, t_in)
    if dim.name == "alt":  # level-outs to every target; the altitude valid in [alt_min, alt_max]
        grid = (compiled_search.ALT, True, 0, 0, 0.0, prm.vertical_rate, dim.targets())
        grid += (prm.alt_min, prm.alt_max, prm.vertical_accel)
    else:
        maxl, maxr = dim.max_steps(own)  # the velocity, and with it the grid, is the same at every pivot
        valid = dim.valid(own)
        dim.clear()
        grid = (_CODE[dim.name], valid, maxl, maxr, dim.step(), dim.rate(), _NO_TARGETS, 0.0, 0.0, 0.0)
    return compiled_search.last_time(own, intr, t_in, det.params, prm.lookahead, *grid)


def pivot_search(prm: BandsParams, dim, own, intr, det: WCV, t_in: float) -> float:
    """The bisection of :func:`last_time`, one candidate sweep per pivot in Python (an instantaneous
    dimension, or the band search run uncompiled).

    Parameters
    ----------
    prm : BandsParams
        The band parameters.
    dim : Dimension
        The dimension searched.
    own, intr : numpy.ndarray
        (6,) each: position (m) and velocity (m/s) now.
    det : WCV
        The corrective volume.
    t_in : float
        When its loss starts (s, > 0).

    Returns
    -------
    float
        The last time to manoeuvre (s); -inf when it is already too late.
    """
    th = det.params[0]
    red_t, green_t, pivot = t_in, 0.0, 0.0
    while red_t - green_t > 0.5:
        o = np.concatenate([own[:3] + pivot * own[3:], own[3:]])
        i = np.concatenate([intr[:3] + pivot * intr[3:], intr[3:]])
        d = o - i
        red = bk.violation(d[0], d[1], d[2], d[3], d[4], d[5], th)
        if not red and dim.valid(o):
            red = not dim.any_green(
                o, i[None, :3], i[None, 3:], Check(det, 0.0, np.array([prm.lookahead]), los_step=False)
            )
        dim.clear()
        if red:
            red_t = pivot
        else:
            green_t = pivot
        pivot = 0.5 * (red_t + green_t)
    return -math.inf if green_t == 0.0 else green_t
