"""simulate (ground): Monte Carlo of the ballistic descent -> impact kernel.

Draws the paper's Table 3 distributions (seeded), drops every sample
(models.ground.descent via models.ground.impact) and histograms the impact offsets on the
map grid: P_fall(k) and the fatality-weighted K_fat(k).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.ground import impact
from models.ground.impact import MonteCarlo
from models.ground.vehicle import UAV


@dataclass(frozen=True)
class ImpactModel:
    kernel: impact.Kernel
    distance: np.ndarray  # horizontal distance of each sample's impact from the failure point, m (float32)
    energy: np.ndarray  # J (float32)
    p_fat: np.ndarray  # P_fat|impact per sample (float32)
    mean_p_fat: float


def run(uav: UAV, mc: MonteCarlo, cell: float, seed: int) -> ImpactModel:
    rng = np.random.default_rng([seed, mc.seed])
    d = impact.draw(
        rng,
        mc.samples,
        cd_mean=uav.cd_mean,
        cd_sd=uav.cd_sd,
        cd_min=uav.cd_min,
        speed_mean=uav.speed_mean,
        speed_sd=uav.speed_sd,
        vs_mean=uav.vs_mean,
        vs_sd=uav.vs_sd,
        height_mean=uav.height_mean,
        height_sd=uav.height_sd,
        wind_sigma=uav.wind_sigma,
    )
    imp = impact.fall(d, uav.mass, uav.frontal_area, model=mc.model, alpha=uav.fatality_alpha, e0=uav.fatality_e0)
    k = impact.kernel(imp, cell, mc.kernel_half_width)
    return ImpactModel(
        kernel=k,
        distance=np.hypot(imp.dx, imp.dy).astype(np.float32),
        energy=imp.energy.astype(np.float32),
        p_fat=imp.p_fat.astype(np.float32),
        mean_p_fat=float(imp.p_fat.mean()),
    )
