"""Probability of fatality given an impact, and the exposed area (docs/models.md B, paper eqs. 5, 7, 8).

P_fat|impact = 1 / (1 + exp(-alpha (E - E0))),   E = 1/2 W V_impact^2
A_exp = 0.220464 * W        (W in kg, as printed; the factor is a config value)
"""

import numpy as np


def impact_energy(mass, speed):
    """Kinetic energy at impact, J."""
    return 0.5 * np.asarray(mass, float) * np.asarray(speed, float) ** 2


def p_fatality(energy, alpha, e0):
    """Logistic fatality probability of an impact with kinetic energy ``energy`` (J)."""
    return 1.0 / (1.0 + np.exp(-alpha * (np.asarray(energy, float) - e0)))


def exposed_area(mass, factor):
    """Area (m^2) in which a person is struck, linear in the vehicle mass."""
    return factor * np.asarray(mass, float)
