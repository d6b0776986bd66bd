"""Probability of fatality given an impact, and the exposed area (docs/models.md B, paper eqs. 5, 7, 8).

P_fat|impact = 1 / (1 + exp(-alpha (E - E0))),   E = 1/2 W V_impact^2
A_exp = 0.220464 * W        (W in kg, as printed; the factor is a config value)
"""

import numpy as np


def impact_energy(mass, speed):
    """Kinetic energy at impact, J.

    Parameters
    ----------
    mass : array_like
        Mass (kg).
    speed : array_like
        Impact speed (m/s).

    Returns
    -------
    numpy.ndarray
        m v^2 / 2 (J).
    """
    return 0.5 * np.asarray(mass, float) * np.asarray(speed, float) ** 2


def p_fatality(energy, alpha, e0):
    """Logistic fatality probability of an impact with kinetic energy ``energy`` (J).

    Parameters
    ----------
    energy : array_like
        Impact energy (J).
    alpha : float
        The logistic's slope (1/J).
    e0 : float
        The energy of a 50 % probability (J).

    Returns
    -------
    numpy.ndarray
        1 / (1 + exp(-alpha (E - E0))).
    """
    return 1.0 / (1.0 + np.exp(-alpha * (np.asarray(energy, float) - e0)))


def exposed_area(mass, factor):
    """Area (m^2) in which a person is struck, linear in the vehicle mass.

    Parameters
    ----------
    mass : array_like
        The vehicle's mass (kg).
    factor : float
        Area per mass (m^2/kg).

    Returns
    -------
    numpy.ndarray
        The exposed area (m^2).
    """
    return factor * np.asarray(mass, float)
