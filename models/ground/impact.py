"""Monte Carlo impact distribution of a failing UAV (docs/models.md B, paper Fig. 4).

Draws (paper Table 3): Cd ~ N, airspeed ~ N, vertical speed ~ N (positive
down), height ~ N, flight direction ~ U(0, 2pi), wind direction ~ U(0, 2pi),
wind speed ~ Rayleigh(sigma).  Each sample falls ballistically in the
air-relative frame (models.ground.descent) along its heading; the wind then drifts
the whole fall: impact offset = d_air * (sin psi, cos psi) + w * t_fall.
Impact speed for the energy is ground-relative (air-relative impact velocity
plus the wind).

The impact kernel on the map grid (cell side a) holds, for every cell offset
k = (impact - failure point) / a,

    P_fall(k)     = (samples landing in k) / N
    K_fat(k)      = sum over those samples of P_fat|impact / N

so that K_fat(k) = P_fall(k) * E[P_fat|impact | k].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.ground import descent, fatality


@dataclass(frozen=True)
class MonteCarlo:
    """How the impact PDF is sampled (built by ``config.ground.models.monte_carlo_of``)."""

    samples: int
    seed: int
    model: str  # "casex" (closed form) | "ode" (coupled drag ODE)
    kernel_half_width: float | None  # m; None: every sampled impact inside the kernel


@dataclass(frozen=True)
class Draws:
    cd: np.ndarray
    speed: np.ndarray  # air-relative horizontal speed, m/s
    vs_down: np.ndarray  # m/s, positive down
    height: np.ndarray  # m
    heading: np.ndarray  # rad, clockwise from north
    wind_dir: np.ndarray  # rad, direction the air moves toward
    wind_speed: np.ndarray  # m/s


def draw(
    rng: np.random.Generator,
    n: int,
    *,
    cd_mean,
    cd_sd,
    cd_min,
    speed_mean,
    speed_sd,
    vs_mean,
    vs_sd,
    height_mean,
    height_sd,
    wind_sigma,
) -> Draws:
    """The Monte Carlo's draws of a failure (paper Table 3's distributions).

    Parameters
    ----------
    rng : numpy.random.Generator
        The random stream.
    n : int
        Number of draws.
    cd_mean, cd_sd, cd_min : float
        The drag coefficient: normal, at least ``cd_min``.
    speed_mean, speed_sd : float
        The horizontal airspeed (m/s): |normal|, at least the vertical speed.
    vs_mean, vs_sd : float
        The downward vertical speed (m/s): normal.
    height_mean, height_sd : float
        The height of the failure (m): normal, at least 0.1 m.
    wind_sigma : float
        The wind speed's Rayleigh parameter (m/s; 0: no wind); its direction and the heading uniform.

    Returns
    -------
    Draws
        One row per draw.
    """
    cd = np.maximum(rng.normal(cd_mean, cd_sd, n), cd_min)
    speed = np.abs(rng.normal(speed_mean, speed_sd, n))
    vs = rng.normal(vs_mean, vs_sd, n)
    height = np.maximum(rng.normal(height_mean, height_sd, n), 0.1)
    heading = rng.uniform(0.0, 2 * np.pi, n)
    wind_dir = rng.uniform(0.0, 2 * np.pi, n)
    wind = rng.rayleigh(wind_sigma, n) if wind_sigma > 0 else np.zeros(n)
    return Draws(cd, np.maximum(speed, vs), vs, height, heading, wind_dir, wind)


@dataclass(frozen=True)
class Impacts:
    dx: np.ndarray  # east offset of the impact point from the failure point, m
    dy: np.ndarray  # north offset, m
    time: np.ndarray  # s
    speed: np.ndarray  # ground-relative impact speed, m/s
    energy: np.ndarray  # J
    p_fat: np.ndarray  # P_fat|impact per sample


def fall(d: Draws, mass, area, *, model: str, alpha: float, e0: float) -> Impacts:
    """Impact point, speed and fatality probability of every draw.

    Parameters
    ----------
    d : Draws
        The failures.
    mass, area : float
        The vehicle's mass (kg) and frontal area (m^2).
    model : str
        ``casex`` (the closed form) or the integrated descent (``models.ground.descent``).
    alpha, e0 : float
        The fatality logistic's slope (1/J) and midpoint (J).

    Returns
    -------
    Impacts
        Per draw the impact's east and north offset from the failure point (m, the wind's drift
        included), fall time (s), ground-relative speed (m/s), energy (J) and P_fat|impact.
    """
    if model == "casex":
        out = descent.closed_form(mass, area, d.cd, d.height, d.speed, d.vs_down)
    else:
        out = descent.ode_batch(mass, area, d.cd, d.height, d.speed, d.vs_down)
    sx, cx = np.sin(d.heading), np.cos(d.heading)
    wx, wy = d.wind_speed * np.sin(d.wind_dir), d.wind_speed * np.cos(d.wind_dir)
    dx = out.distance * sx + wx * out.time
    dy = out.distance * cx + wy * out.time
    vx_g = out.vx * sx + wx
    vy_g = out.vx * cx + wy
    speed = np.sqrt(vx_g**2 + vy_g**2 + out.vy**2)
    energy = fatality.impact_energy(mass, speed)
    return Impacts(dx, dy, out.time, speed, energy, fatality.p_fatality(energy, alpha, e0))


@dataclass(frozen=True)
class Kernel:
    """Impact kernels on the grid; index [r, c] is offset (row r - half, col c - half),
    rows growing southward (raster order)."""

    p_fall: np.ndarray
    k_fat: np.ndarray
    half: int
    cell: float


def kernel(imp: Impacts, cell: float, half_width: float | None) -> Kernel:
    """Histogram the impact offsets into grid cells centred on the failure cell.

    Parameters
    ----------
    imp : Impacts
        The Monte Carlo's impacts.
    cell : float
        The grid's cell (m).
    half_width : float, optional
        The kernel's reach (m); None: the farthest impact.

    Returns
    -------
    Kernel
        P(fall in the offset cell) and that probability weighted by P_fat|impact, each (2 half + 1)
        square, rows growing southward.
    """
    reach = np.max(np.abs(np.concatenate([imp.dx, imp.dy]))) if half_width is None else half_width
    half = int(np.ceil(reach / cell - 0.5))
    col = np.rint(imp.dx / cell).astype(int) + half
    row = half - np.rint(imp.dy / cell).astype(int)
    size = 2 * half + 1
    keep = (col >= 0) & (col < size) & (row >= 0) & (row < size)
    n = len(imp.dx)
    flat = row[keep] * size + col[keep]
    p_fall = np.bincount(flat, minlength=size * size).reshape(size, size) / n
    k_fat = np.bincount(flat, weights=imp.p_fat[keep], minlength=size * size).reshape(size, size) / n
    return Kernel(p_fall=p_fall, k_fat=k_fat, half=half, cell=cell)
