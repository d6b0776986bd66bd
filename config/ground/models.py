"""The ``ground`` kind's config turned into the SI objects of ``models.ground``: the UAV and its weight
class, the Monte Carlo, the exposure layers, the route and its end points."""

from __future__ import annotations

from config.errors import ConfigError
from config.ground.schema import GroundScenarioConf, MonteCarloConf, RiskRouteConf, Source, UAVConf, WeightClassConf
from models.ground.exposure import CoverLayer, ExposureParams, TrafficLayer
from models.ground.fatality import exposed_area
from models.ground.impact import MonteCarlo
from models.ground.route import RouteParams
from models.ground.vehicle import UAV


def weight_class_of(v: UAVConf) -> WeightClassConf:
    classes = sorted(v.weight_classes, key=lambda c: c.max_mass_kg)
    if v.weight_class is not None:
        by_name = {c.name: c for c in classes}
        if v.weight_class not in by_name:
            raise ConfigError(f"vehicle.weight_class: got {v.weight_class!r}; expected one of {', '.join(by_name)}")
        return by_name[v.weight_class]
    for c in classes:
        if v.mass_kg <= c.max_mass_kg:
            return c
    raise ConfigError(
        f"vehicle.mass_kg: got {v.mass_kg!r}; expected at most {classes[-1].max_mass_kg} kg (the heaviest weight class)"
    )


def uav_of(v: UAVConf):

    return UAV(
        mass=v.mass_kg,
        frontal_area=v.frontal_area_m2,
        cd_mean=v.cd_mean,
        cd_sd=v.cd_sd,
        cd_min=v.cd_min,
        speed_mean=v.speed_mean_mps,
        speed_sd=v.speed_sd_mps,
        vs_mean=v.vs_mean_mps,
        vs_sd=v.vs_sd_mps,
        height_mean=v.height_mean_m,
        height_sd=v.height_sd_m,
        wind_sigma=v.wind_rayleigh_sigma_mps,
        fatality_alpha=v.fatality_alpha_per_j,
        fatality_e0=v.fatality_e0_j,
        exposed_area=float(exposed_area(v.mass_kg, v.exposed_area_m2_per_kg)),
        failure_rate=weight_class_of(v).failure_rate_per_h / 3600.0,
    )


def monte_carlo_of(mc: MonteCarloConf):

    return MonteCarlo(
        samples=int(mc.samples), seed=int(mc.seed), model=mc.model.value, kernel_half_width=mc.kernel_half_width_m
    )


def route_of(r: RiskRouteConf):

    return RouteParams(time_weight=r.time_weight_per_s, fully_connected=r.fully_connected, sample_step=r.sample_step_m)


def exposure_of(sc: GroundScenarioConf, max_cells: int):
    """``max_cells``: the grid the size budget allows (config.budget.ground_max_cells)."""

    b, t = sc.building, sc.traffic
    cover = CoverLayer(
        path=b.path if b.source == Source.geotiff else None,
        seed=b.seed,
        resolution=b.resolution_m,
        correlation=b.correlation_m,
        cover_at_max_density=b.cover_at_max_density,
        cover_at_min_density=b.cover_at_min_density,
        open_at_max_density=b.open_at_max_density,
        open_at_min_density=b.open_at_min_density,
        rivers=b.rivers,
        river_width=b.river_width_m,
        max_cover=b.max_cover,
    )
    traffic = TrafficLayer(
        path=t.path if t.source == Source.geotiff else None,
        seed=t.seed,
        arterials=t.arterials,
        collectors_per_m2_of_urban=t.collectors_per_km2_of_urban / 1e6,
        arterial_aadt=t.arterial_aadt,
        collector_aadt=t.collector_aadt,
        speed=t.speed_kmh / 3.6,
        occupancy=t.occupancy,
    )
    return ExposureParams(
        region=sc.region,
        census_year=sc.census_year,
        crs=sc.crs,
        cell=sc.cell_m,
        population_path=sc.population_path,
        residual_weight=sc.residual_weight,
        building_shelter=sc.building_shelter,
        cover=cover,
        traffic=traffic,
        max_cells=max_cells,
    )


def endpoints_of(sc: GroundScenarioConf) -> dict:
    """Start and goal (deg) with the CRS and region they are checked against."""
    return {
        "start": (sc.start.lat_deg, sc.start.lon_deg),
        "goal": (sc.goal.lat_deg, sc.goal.lon_deg),
        "crs": sc.crs,
        "region": sc.region,
    }
