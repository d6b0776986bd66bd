"""Shared test helpers: DWC thresholds as DAIDALUS ships them, traffic generators."""
import numpy as np

from models import units as u
from models.wellclear import Alerter, WCVThresholds

D = 0.66 * u.NMI
PHASE_I = Alerter(
    levels=(
        WCVThresholds(D, 700 * u.FT, 35.0, 0.0, 55.0, 75.0, "NONE"),
        WCVThresholds(D, 450 * u.FT, 35.0, 0.0, 55.0, 75.0, "MID"),
        WCVThresholds(D, 450 * u.FT, 35.0, 0.0, 25.0, 55.0, "NEAR"),
    ),
    lookahead=180.0,
)


def traffic(n, density_nmi2=100.0, seed=0, climbing=0.2):
    """BlueSky-style random traffic: uniform square, 1 aircraft per density_nmi2."""
    rng = np.random.default_rng(seed)
    side = np.sqrt(n * density_nmi2) * u.NMI
    x, y = rng.uniform(0, side, n), rng.uniform(0, side, n)
    z = rng.uniform(30000, 40000, n) * u.FT
    hdg = rng.uniform(0, 2 * np.pi, n)
    gs = rng.uniform(380, 500, n) * u.KT
    vs = np.where(rng.random(n) < climbing, rng.choice([-1, 1], n) * rng.uniform(500, 2500, n), 0.0) * u.FPM
    return np.column_stack([x, y, z, gs * np.sin(hdg), gs * np.cos(hdg), vs])
