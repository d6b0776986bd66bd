"""simulate (ground): Monte Carlo of the ballistic descent -> impact kernel.

Draws the paper's Table 3 distributions (seeded), drops every sample
(models.descent via models.impact) and histograms the impact offsets on the
map grid: P_fall(k) and the fatality-weighted K_fat(k).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from config import ground
from models.ground import impact


@dataclass(frozen=True)
class ImpactModel:
    kernel: impact.Kernel
    distance: np.ndarray  # horizontal distance of each sample's impact from the failure point, m (float32)
    energy: np.ndarray  # J (float32)
    p_fat: np.ndarray  # P_fat|impact per sample (float32)
    mean_p_fat: float


def run(vehicle: ground.UAVConf, mc: ground.MonteCarloConf, cell: float, seed: int) -> ImpactModel:
    rng = np.random.default_rng([seed, mc.seed])
    d = impact.draw(rng, mc.samples, cd_mean=vehicle.cd_mean, cd_sd=vehicle.cd_sd, cd_min=vehicle.cd_min,
                    speed_mean=vehicle.speed_mean_mps, speed_sd=vehicle.speed_sd_mps, vs_mean=vehicle.vs_mean_mps,
                    vs_sd=vehicle.vs_sd_mps, height_mean=vehicle.height_mean_m, height_sd=vehicle.height_sd_m,
                    wind_sigma=vehicle.wind_rayleigh_sigma_mps)
    imp = impact.fall(d, vehicle.mass_kg, vehicle.frontal_area_m2, model=mc.model.value,
                      alpha=vehicle.fatality_alpha_per_j, e0=vehicle.fatality_e0_j)
    k = impact.kernel(imp, cell, mc.kernel_half_width_m)
    return ImpactModel(kernel=k, distance=np.hypot(imp.dx, imp.dy).astype(np.float32),
                       energy=imp.energy.astype(np.float32), p_fat=imp.p_fat.astype(np.float32),
                       mean_p_fat=float(imp.p_fat.mean()))
