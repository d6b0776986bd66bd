"""Ground risk map (docs/models.md B, paper eq. 2, Fig. 11).

For a failure above cell c:

    P_fat|event(c) = sum_k P_fall(k - c) P_fat|impact(k - c) S(k) rho(k) A_exp
                   = A_exp * sum_o K_fat(o) rho_exp(c + o)

with rho_exp = exposed people per m^2 and K_fat the fatality-weighted impact
kernel (models.ground.impact).  That is a cross-correlation of the exposure map
with the kernel (a convolution with the kernel flipped; the kernel is not
symmetric under wind), computed by FFT.
"""

import numpy as np
from scipy import signal


def risk_map(exposed_people, cell, k_fat, exposed_area):
    """P_fat|event per cell; ``k_fat`` indexed [row, col] = offset (row - half, col - half).

    Parameters
    ----------
    exposed_people : numpy.ndarray
        People exposed per cell.
    cell : float
        The cell's side (m).
    k_fat : numpy.ndarray
        The fatality kernel: P(impact in the offset cell) x P_fat|impact.
    exposed_area : float
        The area in which a person is struck (m^2).

    Returns
    -------
    numpy.ndarray
        P_fat|event per cell of failure: the people density correlated with the kernel (FFT)
        times the exposed area, at least 0.
    """
    rho = exposed_people / (cell * cell)
    out = signal.correlate(rho, k_fat, mode="same", method="fft") * exposed_area
    return np.maximum(out, 0.0)
