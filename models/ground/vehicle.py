"""The UAV of a ground-risk study in SI (paper Table 3 and its Table 2 failure rate).

Built once from the vehicle config (``config.ground.models.uav_of``).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class UAV:
    mass: float  # kg
    frontal_area: float  # m^2
    cd_mean: float  # drag coefficient N(mean, sd), clipped below at cd_min
    cd_sd: float
    cd_min: float
    speed_mean: float  # m/s, horizontal speed at failure N(mean, sd)
    speed_sd: float
    vs_mean: float  # m/s, vertical speed at failure (positive down)
    vs_sd: float
    height_mean: float  # m
    height_sd: float
    wind_sigma: float  # m/s, Rayleigh scale of the wind speed
    fatality_alpha: float  # 1/J, P_fat|impact = 1 / (1 + exp(-alpha (E - E0)))
    fatality_e0: float  # J
    exposed_area: float  # m^2, A_exp
    failure_rate: float  # 1/s, failures per second of flight
