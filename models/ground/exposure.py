"""People exposed to a falling UAV, per grid cell (docs/models.md B, paper Figs. 7-10).

* Residents: each census zone's population spread over its cells by a
  dasymetric weight w = building cover + w0 (w0 keeps some residents in
  cells without buildings):  N_res(k) = Pop_zone * w(k) / sum_zone w.
* Shelter: people indoors are safe; the unsheltered share is
  S(k) = 1 - s_b * cover(k).
* People in cars (unsheltered): a road carrying AADT vehicles/day at speed v
  holds AADT/86400 * (a / v) vehicles in a cell of side a at any time, times
  the occupancy.
* Exposed people: N_exp(k) = S(k) N_res(k) + N_car(k).

No open building-cover or traffic raster exists for this city here, so both
have seeded synthetic generators (documented below); real rasters can be
passed instead (GeoTIFF, see formats.geodata).

Synthetic building cover (at the paper's 100 m): a share of every zone is
open land (no buildings), from ``open_max`` of the sparsest zone down to
``open_min`` of the densest, placed where a smooth random field (length
scale ``correlation``) is lowest, so open land forms connected patches and
corridors, plus ``rivers`` meandering open corridors crossing the city
from south to north (the city's streams and their banks); on built land the mean cover rises linearly with the log of the
zone's population density, from ``cover_min`` to ``cover_max``, with a
smooth lognormal texture; values are clipped to the legal maximum.  Synthetic roads:
``n_arterials`` straight arterials between random points on the map edge
and short (1 km) collectors placed in the densest zones.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage


@dataclass(frozen=True)
class CoverLayer:
    """Building cover: a GeoTIFF (``path``) or the seeded synthetic field."""

    path: str | None
    seed: int
    resolution: float  # m, cell of the synthetic field
    correlation: float  # m, its length scale
    cover_at_max_density: float  # mean cover of built cells, densest zone
    cover_at_min_density: float
    open_at_max_density: float  # share of open land, densest zone
    open_at_min_density: float
    rivers: int  # open stream corridors
    river_width: float  # m
    max_cover: float


@dataclass(frozen=True)
class TrafficLayer:
    """People in cars: a GeoTIFF (``path``) or the seeded synthetic road layer."""

    path: str | None
    seed: int
    arterials: int
    collectors_per_m2_of_urban: float
    arterial_aadt: float  # vehicles per day, both directions
    collector_aadt: float
    speed: float  # m/s
    occupancy: float  # people per vehicle


@dataclass(frozen=True)
class ExposureParams:
    """Everything the exposure map is built from (``config.ground.models.exposure_of``)."""

    region: str  # census ADM1 name
    census_year: int
    crs: str  # projected CRS of the grid
    cell: float  # m
    population_path: str | None  # GeoTIFF of residents instead of the census
    residual_weight: float  # dasymetric weight of a cell without buildings
    building_shelter: float  # S = 1 - building_shelter * cover
    cover: CoverLayer
    traffic: TrafficLayer
    max_cells: int  # the largest grid the run's size budget allows


def zone_density_index(zone, zone_pop, zone_area):
    """Per cell, the zone's log population density scaled to [0, 1] (0 outside zones).

    Parameters
    ----------
    zone : numpy.ndarray
        int per cell: the census zone (0 outside every zone).
    zone_pop, zone_area : numpy.ndarray
        Per zone its residents and area (m^2); index 0 is outside.

    Returns
    -------
    numpy.ndarray
        The density index per cell.
    """
    dens = np.log(np.maximum(zone_pop / np.maximum(zone_area, 1.0), 1e-9))
    lo, hi = dens[1:].min(), dens[1:].max()
    u = (dens - lo) / max(hi - lo, 1e-12)
    u[0] = 0.0
    return u[zone]


def river_mask(shape, *, seed, rivers, width_cells, meander=0.35):
    """Open corridors of ``rivers`` meandering streams crossing the map south to north.

    Parameters
    ----------
    shape : tuple of int
        The grid's (rows, cols).
    seed : int
        The streams' seed.
    rivers : int
        How many streams.
    width_cells : int
        Their width (cells).
    meander : float
        How far a stream drifts sideways per row (cells).

    Returns
    -------
    numpy.ndarray
        bool per cell: on a stream.
    """
    from skimage.draw import line  # lazy: start-up (skimage about 0.1 s to import), only this path needs it

    rng = np.random.default_rng(seed)
    nr, nc = shape
    mask = np.zeros(shape, bool)
    for _ in range(rivers):
        c = rng.uniform(0.15, 0.85) * (nc - 1)
        drift = 0.0
        rows = np.arange(nr - 1, -1, -1)
        cols = np.empty(nr)
        for k in range(nr):
            drift = 0.9 * drift + meander * rng.standard_normal()
            c = float(np.clip(c + drift, 0, nc - 1))
            cols[k] = c
        for k in range(nr - 1):
            rr, cc = line(int(rows[k]), int(cols[k]), int(rows[k + 1]), int(cols[k + 1]))
            mask[rr, cc] = True
    grow = int(round((width_cells - 1) / 2))
    if grow >= 1:  # (iterations=0 would mean "until nothing changes" in scipy)
        mask = ndimage.binary_dilation(mask, iterations=grow)
    return mask


def synthetic_cover(
    zone_coarse,
    u_coarse,
    *,
    seed,
    correlation_cells,
    cover_min,
    cover_max,
    max_cover,
    open_min,
    open_max,
    rivers=0,
    river_width_cells=2,
    texture_sigma=0.6,
):
    """Building-to-land ratio on a coarse grid (see module docstring).

    One smooth standard-normal field z decides both where land is open (no
    buildings: parks, rivers, fields) - the cells whose z falls below the
    open-land quantile of their zone's density - and the cover of built
    cells, mean(u) * exp(sigma z' - sigma^2/2) with an independent smooth z'.

    Parameters
    ----------
    zone_coarse, u_coarse : numpy.ndarray
        The coarse grid's zones and density index (:func:`zone_density_index`).
    seed : int
        The fields' seed.
    correlation_cells : float
        The fields' correlation length (coarse cells).
    cover_min, cover_max, max_cover : float
        The mean cover at density index 0 and 1, and the cover's cap.
    open_min, open_max : float
        The share of open land at density index 1 and 0.
    rivers, river_width_cells : int
        Streams made open land (:func:`river_mask`).
    texture_sigma : float
        The lognormal spread of built cells' cover.

    Returns
    -------
    numpy.ndarray
        The building-to-land ratio per coarse cell (0 on open land and outside zones).
    """
    from scipy.special import ndtri  # lazy: start-up (scipy about 0.3 s to import), only this path needs it

    rng = np.random.default_rng(seed)

    def field():
        z = ndimage.gaussian_filter(rng.standard_normal(zone_coarse.shape), correlation_cells, mode="reflect")
        return (z - z.mean()) / max(z.std(), 1e-12)

    z_open, z_tex = field(), field()
    open_frac = open_min + (open_max - open_min) * (1.0 - u_coarse)
    is_open = z_open < ndtri(np.clip(open_frac, 1e-6, 1 - 1e-6))
    if rivers:
        is_open |= river_mask(zone_coarse.shape, seed=seed + 1, rivers=rivers, width_cells=river_width_cells)
    mean = cover_min + (cover_max - cover_min) * u_coarse
    cover = np.clip(mean * np.exp(texture_sigma * z_tex - 0.5 * texture_sigma**2), 0.0, max_cover)
    return np.where((zone_coarse > 0) & ~is_open, cover, 0.0)


def upsample(coarse, factor: int, shape):
    """Nearest-neighbour refinement of a coarse raster onto the fine grid.

    Parameters
    ----------
    coarse : numpy.ndarray
        The coarse raster.
    factor : int
        Fine cells per coarse cell along each axis.
    shape : tuple of int
        The fine grid's shape (cut or padded with zeros).

    Returns
    -------
    numpy.ndarray
        The fine raster.
    """
    fine = np.repeat(np.repeat(coarse, factor, axis=0), factor, axis=1)
    out = np.zeros(shape, dtype=fine.dtype)
    r, c = min(shape[0], fine.shape[0]), min(shape[1], fine.shape[1])
    out[:r, :c] = fine[:r, :c]
    return out


def dasymetric(zone, zone_pop, weight):
    """Residents per cell: zone populations spread in proportion to ``weight``.

    Parameters
    ----------
    zone : numpy.ndarray
        int per cell: the census zone (0 outside).
    zone_pop : numpy.ndarray
        Residents per zone.
    weight : numpy.ndarray
        Per cell, the share of its zone's people it receives (e.g. the building cover).

    Returns
    -------
    numpy.ndarray
        Residents per cell; a zone's cells sum to its population where its weights are not all 0.
    """
    nz = len(zone_pop)
    total = np.bincount(zone.ravel(), weights=weight.ravel(), minlength=nz)
    share = np.where(total > 0, zone_pop / np.where(total > 0, total, 1.0), 0.0)
    res = weight * share[zone]
    res[zone == 0] = 0.0
    return res


def car_occupants(aadt, speed_mps, cell, occupancy):
    """People in cars in one road cell at any moment.

    Parameters
    ----------
    aadt : float
        The road's annual average daily traffic (vehicles per day).
    speed_mps : float
        Their speed (m/s).
    cell : float
        The cell's side (m).
    occupancy : float
        People per car.

    Returns
    -------
    float
        AADT / 86400 x the time to cross the cell x the occupancy.
    """
    return aadt / 86400.0 * (cell / speed_mps) * occupancy


def synthetic_roads(inside, urban, *, seed, cell, n_arterials, collectors, arterial_occupants, collector_occupants):
    """People in cars per cell from a seeded synthetic road layer.

    Parameters
    ----------
    inside, urban : numpy.ndarray
        bool per cell: inside the study area, and urban.
    seed : int
        The layer's seed.
    cell : float
        The cell's side (m).
    n_arterials, collectors : int
        How many arterial roads cross the area edge to edge, and how many 1-km collector segments
        lie in urban cells.
    arterial_occupants, collector_occupants : float
        People in cars per road cell of each class.

    Returns
    -------
    numpy.ndarray
        People in cars per cell (0 outside the area).
    """
    from skimage.draw import line  # lazy: start-up (skimage about 0.1 s to import), only this path needs it

    rng = np.random.default_rng(seed)
    nr, nc = inside.shape
    cars = np.zeros(inside.shape)

    def edge_point():
        side = rng.integers(4)
        t = rng.uniform()
        return [(0, t * (nc - 1)), (nr - 1, t * (nc - 1)), (t * (nr - 1), 0), (t * (nr - 1), nc - 1)][side]

    for _ in range(n_arterials):
        (r0, c0), (r1, c1) = edge_point(), edge_point()
        rr, cc = line(int(r0), int(c0), int(r1), int(c1))
        cars[rr, cc] += arterial_occupants
    cand = np.flatnonzero(urban.ravel())
    half = 500.0 / cell
    for _ in range(int(collectors) if len(cand) else 0):
        k = cand[rng.integers(len(cand))]
        r, c = divmod(k, nc)
        ang = rng.uniform(0, np.pi)
        r0, c0 = r - half * np.cos(ang), c - half * np.sin(ang)
        r1, c1 = r + half * np.cos(ang), c + half * np.sin(ang)
        rr, cc = line(
            int(np.clip(r0, 0, nr - 1)),
            int(np.clip(c0, 0, nc - 1)),
            int(np.clip(r1, 0, nr - 1)),
            int(np.clip(c1, 0, nc - 1)),
        )
        cars[rr, cc] += collector_occupants
    return np.where(inside, cars, 0.0)


def exposed(residents, cover, cars, building_shelter):
    """N_exp = S * N_res + N_car with S = 1 - s_b * cover.

    Parameters
    ----------
    residents, cover, cars : numpy.ndarray
        Per cell the residents, the building cover and the people in cars.
    building_shelter : float
        s_b: the share of a building's people it shelters.

    Returns
    -------
    numpy.ndarray
        The people exposed per cell.
    """
    shelter = np.clip(1.0 - building_shelter * cover, 0.0, 1.0)
    return shelter * residents + cars
