"""Random en-route traffic for detection benchmarks and tests.

The generator of shared/peers/bluesky.md: uniform in a square holding one
aircraft per ``density_nmi2`` nmi^2 ("busy" = 100, "dense" = 20); heading
U[0, 360) deg, ground speed U[380, 500] kt, altitude U[FL300, FL400], a
share ``climbing`` climbing or descending at 500-2500 fpm.  Rows are SI
states x, y, z, vx, vy, vz.
"""

import numpy as np

from models import units as u


def random_traffic(n, density_nmi2=100.0, seed=0, climbing=0.2):
    """``n`` aircraft of the module's generator, one seeded draw.

    Parameters
    ----------
    n : int
        Number of aircraft.
    density_nmi2 : float
        Square area per aircraft (nmi^2): the square's side is sqrt(n * density) NM.
    seed : int
        Seed of the draw.
    climbing : float
        Share of aircraft climbing or descending (500-2500 ft/min).

    Returns
    -------
    numpy.ndarray
        float (n, 6): x, y, z (m) and vx, vy, vz (m/s).
    """
    rng = np.random.default_rng(seed)
    side = np.sqrt(n * density_nmi2) * u.NMI
    x, y = rng.uniform(0, side, n), rng.uniform(0, side, n)
    z = rng.uniform(30000, 40000, n) * u.FT
    hdg = rng.uniform(0, 2 * np.pi, n)
    gs = rng.uniform(380, 500, n) * u.KT
    vs = np.where(rng.random(n) < climbing, rng.choice([-1, 1], n) * rng.uniform(500, 2500, n), 0.0) * u.FPM
    return np.column_stack([x, y, z, gs * np.sin(hdg), gs * np.cos(hdg), vs])
