"""detect (ground): exposure map -> ground risk map.

``exposure``: census zones rasterised on the grid, building cover and people
in cars (synthetic or GeoTIFF), dasymetric residents, shelter, exposed
people per cell (models.exposure).  ``risk``: P_fat|event per cell, the
exposure correlated with the impact kernel (models.riskmap).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from config import ground
from config.ground import Source
from formats import geodata
from models.ground import exposure as ex
from models.ground import fatality, raster, riskmap


@dataclass(frozen=True)
class Exposure:
    grid: raster.Grid
    zone: np.ndarray  # int32 zone id per cell (0 outside)
    residents: np.ndarray  # float32 people per cell
    cover: np.ndarray  # float32 building-to-land ratio
    cars: np.ndarray  # float32 people in cars per cell
    exposed: np.ndarray  # float64 exposed people per cell
    zone_population: np.ndarray


def exposure(sc: ground.GroundScenarioConf) -> Exposure:
    zones = geodata.load_zones(sc.region, sc.census_year, sc.crs)
    grid = geodata.zones_grid(zones, sc.cell_m, sc.crs)
    zone = geodata.rasterize_zones(zones, grid)
    inside = zone > 0
    u = ex.zone_density_index(zone, zones.population, zones.area)
    b = sc.building
    if b.source == Source.geotiff:
        cover = np.clip(geodata.read_geotiff(b.path, grid, "scenario.building.path"), 0.0, 1.0)
    else:
        factor = max(int(round(b.resolution_m / sc.cell_m)), 1)
        coarse = geodata.coarse_grid(grid, factor)
        zone_c = geodata.rasterize_zones(zones, coarse)
        u_c = ex.zone_density_index(zone_c, zones.population, zones.area)
        cover_c = ex.synthetic_cover(zone_c, u_c, seed=b.seed, correlation_cells=b.correlation_m / coarse.cell,
                                     cover_min=b.cover_at_min_density, cover_max=b.cover_at_max_density,
                                     max_cover=b.max_cover, open_min=b.open_at_max_density,
                                     open_max=b.open_at_min_density, rivers=b.rivers,
                                     river_width_cells=max(b.river_width_m / coarse.cell, 1.0))
        cover = ex.upsample(cover_c, factor, grid.shape)
    cover = np.where(inside, cover, 0.0)
    if sc.population_path:
        residents = geodata.read_geotiff(sc.population_path, grid, "scenario.population_path")
    else:
        residents = ex.dasymetric(zone, zones.population, cover + sc.residual_weight)
    t = sc.traffic
    if t.source == Source.geotiff:
        cars = geodata.read_geotiff(t.path, grid, "scenario.traffic.path")
    else:
        v = t.speed_kmh / 3.6
        urban = inside & (u > 0.75)
        n_coll = t.collectors_per_km2_of_urban * urban.sum() * sc.cell_m**2 / 1e6
        cars = ex.synthetic_roads(inside, urban, seed=t.seed, cell=sc.cell_m, n_arterials=t.arterials,
                                  collectors=n_coll,
                                  arterial_occupants=ex.car_occupants(t.arterial_aadt, v, sc.cell_m, t.occupancy),
                                  collector_occupants=ex.car_occupants(t.collector_aadt, v, sc.cell_m, t.occupancy))
    exposed = ex.exposed(residents, cover, cars, sc.building_shelter)
    return Exposure(grid=grid, zone=zone, residents=residents.astype(np.float32), cover=cover.astype(np.float32),
                    cars=cars.astype(np.float32), exposed=exposed, zone_population=zones.population)


def risk(exp: Exposure, kernel, vehicle: ground.UAVConf) -> np.ndarray:
    """P_fat|event per cell."""
    a_exp = float(fatality.exposed_area(vehicle.mass_kg, vehicle.exposed_area_m2_per_kg))
    return riskmap.risk_map(exp.exposed, exp.grid.cell, kernel.k_fat, a_exp)
