"""Radar detections of a target in Poisson clutter (docs/models.md C, paper eqs. 26-27).

Per scan: the target-originated measurement z = H x + v, v ~ N(0, R), is
drawn every scan and kept with probability P_D; the clutter count is
Poisson(lambda * A) with points uniform in a square of side ``2 * half`` (A
its area) centred on z (``center='measurement'``) or on the true position
(``center='truth'``).  Draw order per scan: measurement noise, detection,
count, clutter points, then a random permutation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def scan(rng: np.random.Generator, pos, R_chol, p_detect, clutter_density, half, center="measurement"):
    """(m, 2) detections of one scan and the index of the target's (-1 if missed).

    Parameters
    ----------
    rng : numpy.random.Generator
        The random stream.
    pos : array_like
        The target's true position (2,) (m).
    R_chol : numpy.ndarray
        The Cholesky factor (2, 2) of the measurement noise (m).
    p_detect : float
        The probability that the target is detected.
    clutter_density : float
        Poisson clutter per m^2.
    half : float
        Half the side of the square the clutter falls in (m).
    center : str
        ``measurement`` (the square around the target's measurement) or the true position.

    Returns
    -------
    tuple
        The detections (m, 2) in random order and the index of the target's among them (-1: missed).
    """
    z = np.asarray(pos, float) + R_chol @ rng.standard_normal(2)
    detected = rng.random() < p_detect
    n = rng.poisson(clutter_density * (2 * half) ** 2)
    c = z if center == "measurement" else np.asarray(pos, float)
    clutter = c + rng.uniform(-half, half, (n, 2))
    pts = np.vstack([z[None, :], clutter]) if detected else clutter
    order = rng.permutation(len(pts))
    target_idx = int(np.flatnonzero(order == 0)[0]) if detected else -1
    return pts[order], target_idx


@dataclass(frozen=True)
class ValidationRun:
    """The PDAF validation scenario (paper Table 3), SI."""

    ts_s: float
    steps: int
    x0: tuple  # (x, y, vx, vy) m, m/s
    p0: float
    accel_sd_mps2: float
    q_factor: float
    r_sd_m: float
    p_detect: float
    p_gate: float
    gate_gamma: float
    clutter_density: float  # 1/m^2
    clutter_half_width_m: float
    clutter_center: str  # measurement | truth
    truth_process_noise: bool
    runs: int
    base_seed: int


@dataclass(frozen=True)
class RadarParams:
    """Radar scans and the PDAF of every target in the closed loop (paper Table 5), SI."""

    period_s: float
    p_detect: float
    p_gate: float
    gate_gamma: float
    clutter_density: float  # 1/m^2
    clutter_half_width_m: float
    clutter_center: str
    r_sd_m: float
    accel_sd_mps2: float
    q_factor: float
    p0: float
    validation: ValidationRun
    track_window: object = None  # models.sea.track_window.WindowParams (None: no track maintenance)
