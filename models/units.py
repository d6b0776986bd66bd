"""Unit conversions between the documents' units and SI.

Configs speak ft, kt, fpm, deg, nmi; every model computes in metres, seconds
and radians.  Conversion happens once, at the config boundary
(``config/``), through the constants below.
"""

import math

FT = 0.3048  # m per foot (exact)
NMI = 1852.0  # m per nautical mile (exact)
KT = NMI / 3600.0  # m/s per knot
FPM = FT / 60.0  # m/s per foot per minute
DEG = math.pi / 180.0  # rad per degree
G0 = 9.80665  # standard gravity, m/s^2


def ft(value):
    """feet -> metres

    Parameters
    ----------
    value : float or numpy.ndarray
        A value in ft.

    Returns
    -------
    float or numpy.ndarray
        The same value in m.
    """
    return value * FT


def nmi(value):
    """nautical miles -> metres

    Parameters
    ----------
    value : float or numpy.ndarray
        A value in NM.

    Returns
    -------
    float or numpy.ndarray
        The same value in m.
    """
    return value * NMI


def kt(value):
    """knots -> m/s

    Parameters
    ----------
    value : float or numpy.ndarray
        A value in kt.

    Returns
    -------
    float or numpy.ndarray
        The same value in m/s.
    """
    return value * KT


def fpm(value):
    """feet per minute -> m/s

    Parameters
    ----------
    value : float or numpy.ndarray
        A value in ft/min.

    Returns
    -------
    float or numpy.ndarray
        The same value in m/s.
    """
    return value * FPM
