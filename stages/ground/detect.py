"""detect (ground): exposure map -> ground risk map.

``exposure``: census zones rasterised on the grid, building cover and people
in cars (synthetic or GeoTIFF), dasymetric residents, shelter, exposed
people per cell (models.ground.exposure).  ``risk``: P_fat|event per cell, the
exposure correlated with the impact kernel (models.ground.riskmap).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from config.errors import InputError
from formats import geodata
from models.ground import exposure as ex
from models.ground import raster, riskmap
from models.ground.vehicle import UAV


@dataclass(frozen=True)
class Exposure:
    grid: raster.Grid
    zone: np.ndarray  # int32 zone id per cell (0 outside)
    residents: np.ndarray  # float32 people per cell
    cover: np.ndarray  # float32 building-to-land ratio
    cars: np.ndarray  # float32 people in cars per cell
    exposed: np.ndarray  # float64 exposed people per cell
    zone_population: np.ndarray


def exposure(p: ex.ExposureParams) -> Exposure:
    zones = geodata.load_zones(p.region, p.census_year, p.crs)
    grid = geodata.zones_grid(zones, p.cell, p.crs)
    cells = grid.nrows * grid.ncols
    if cells > p.max_cells:
        raise InputError(
            f"scenario.cell_m: got {p.cell:g}; {p.region} at {p.cell:g} m is a {grid.nrows} x {grid.ncols} "
            f"grid, over the {p.max_cells} cells limits.memory_gib allows; expected a coarser cell"
        )
    if min(grid.nrows, grid.ncols) < 3:
        raise InputError(
            f"scenario.cell_m: got {p.cell:g}; {p.region} at {p.cell:g} m is a {grid.nrows} x {grid.ncols} "
            "grid; expected a cell small enough for at least 3 x 3 cells over the region"
        )
    zone = geodata.rasterize_zones(zones, grid)
    inside = zone > 0
    u = ex.zone_density_index(zone, zones.population, zones.area)
    cover = np.where(inside, _cover(p, zones, grid), 0.0)
    if p.population_path:
        residents = geodata.read_geotiff(p.population_path, grid, "scenario.population_path")
    else:
        residents = ex.dasymetric(zone, zones.population, cover + p.residual_weight)
    cars = _cars(p, grid, inside, u)
    exposed = ex.exposed(residents, cover, cars, p.building_shelter)
    return Exposure(
        grid=grid,
        zone=zone,
        residents=residents.astype(np.float32),
        cover=cover.astype(np.float32),
        cars=cars.astype(np.float32),
        exposed=exposed,
        zone_population=zones.population,
    )


def _cover(p: ex.ExposureParams, zones, grid) -> np.ndarray:
    """Building-to-land ratio per cell: the user's GeoTIFF, or the synthetic cover drawn on a coarser
    grid (cells of ``cover.resolution``) from each zone's density index and upsampled."""
    b = p.cover
    if b.path is not None:
        return np.clip(geodata.read_geotiff(b.path, grid, "scenario.building.path"), 0.0, 1.0)
    factor = max(int(round(b.resolution / p.cell)), 1)
    coarse = geodata.coarse_grid(grid, factor)
    zone_c = geodata.rasterize_zones(zones, coarse)
    u_c = ex.zone_density_index(zone_c, zones.population, zones.area)
    cover_c = ex.synthetic_cover(
        zone_c,
        u_c,
        seed=b.seed,
        correlation_cells=b.correlation / coarse.cell,
        cover_min=b.cover_at_min_density,
        cover_max=b.cover_at_max_density,
        max_cover=b.max_cover,
        open_min=b.open_at_max_density,
        open_max=b.open_at_min_density,
        rivers=b.rivers,
        river_width_cells=max(b.river_width / coarse.cell, 1.0),
    )
    return ex.upsample(cover_c, factor, grid.shape)


def _cars(p: ex.ExposureParams, grid, inside, density_index) -> np.ndarray:
    """People in cars per cell: the user's GeoTIFF, or synthetic arterials and collectors (these in
    proportion to the urban area, density index > 0.75) with occupants from AADT, speed and occupancy."""
    t = p.traffic
    if t.path is not None:
        return geodata.read_geotiff(t.path, grid, "scenario.traffic.path")
    urban = inside & (density_index > 0.75)
    n_coll = t.collectors_per_m2_of_urban * urban.sum() * p.cell**2
    return ex.synthetic_roads(
        inside,
        urban,
        seed=t.seed,
        cell=p.cell,
        n_arterials=t.arterials,
        collectors=n_coll,
        arterial_occupants=ex.car_occupants(t.arterial_aadt, t.speed, p.cell, t.occupancy),
        collector_occupants=ex.car_occupants(t.collector_aadt, t.speed, p.cell, t.occupancy),
    )


def risk(exp: Exposure, kernel, uav: UAV) -> np.ndarray:
    """P_fat|event per cell."""
    return riskmap.risk_map(exp.exposed, exp.grid.cell, kernel.k_fat, uav.exposed_area)
