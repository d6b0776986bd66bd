"""Parameters of the DAIDALUS-style guidance bands (SI): ranges, steps, kinematics, recovery."""

from __future__ import annotations

from dataclasses import dataclass, replace


@dataclass(frozen=True)
class BandsParams:
    """Band ranges, steps and kinematics (SI: m, m/s, m/s^2, rad, s); built from config by
    ``config.resolvers.models.bands_params_of`` -- no values here."""

    lookahead: float
    left_hdir: float
    right_hdir: float
    hs_min: float
    hs_max: float
    vs_min: float
    vs_max: float
    alt_min: float
    alt_max: float
    hdir_step: float
    hs_step: float
    vs_step: float
    alt_step: float
    turn_rate: float
    horizontal_accel: float
    vertical_accel: float
    vertical_rate: float
    recovery: tuple  # hdir, hs, vs, alt
    min_horizontal_recovery: float
    min_vertical_recovery: float
    ca_bands: bool
    ca_factor: float
    horizontal_nmac: float
    vertical_nmac: float
    recovery_stability: float
    corrective_region: str

    def instantaneous(self) -> "BandsParams":
        """The same bands assuming instant manoeuvres (DAIDALUS setInstantaneousBands)."""
        return replace(self, turn_rate=0.0, horizontal_accel=0.0, vertical_accel=0.0, vertical_rate=0.0)
