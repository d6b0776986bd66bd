"""Range and cross-field checks of the ``ground`` kind (:mod:`config.ground.schema`): the scenario's
grid and layers, the UAV, the Monte Carlo and the route; each failure one line naming the field."""

from __future__ import annotations

from config.checks import non_negative as _non_negative
from config.checks import positive as _positive
from config.errors import ConfigError
from config.ground.models import weight_class_of
from config.ground.schema import GroundScenarioConf, RiskRouteConf, Source, UAVConf


def _crs_check(path, crs):
    from pyproj import CRS  # lazy: start-up (pyproj about 0.2 s to import), only this path needs it
    from pyproj.exceptions import CRSError  # lazy: start-up (pyproj about 0.2 s to import), only this path needs it

    try:
        c = CRS.from_user_input(crs)
    except CRSError:
        raise ConfigError(
            f"{path}: got {crs!r}; expected a coordinate reference system pyproj knows "
            "(a projected one in metres, e.g. EPSG:5179)"
        ) from None
    if not c.is_projected:
        raise ConfigError(f"{path}: got {crs!r}; expected a projected CRS in metres (e.g. EPSG:5179)")


def validate(cfg) -> None:
    sc: GroundScenarioConf = cfg.scenario
    v: UAVConf = cfg.vehicle
    r: RiskRouteConf = cfg.solver
    _positive("scenario.cell_m", sc.cell_m)
    _crs_check("scenario.crs", sc.crs)
    if not 1900 <= sc.census_year <= 2100:
        raise ConfigError(f"scenario.census_year: got {sc.census_year!r}; expected a census year such as 2020")
    if (sc.start.lat_deg, sc.start.lon_deg) == (sc.goal.lat_deg, sc.goal.lon_deg):
        raise ConfigError(
            f"scenario.goal: got the start position {(sc.goal.lat_deg, sc.goal.lon_deg)}; "
            "expected a goal away from the start"
        )
    if sc.monte_carlo.kernel_half_width_m is not None:
        _positive("scenario.monte_carlo.kernel_half_width_m", sc.monte_carlo.kernel_half_width_m)
    if sc.traffic.arterials < 0:
        raise ConfigError(f"scenario.traffic.arterials: got {sc.traffic.arterials!r}; expected a count >= 0")
    for name in ("start", "goal"):
        p = getattr(sc, name)
        if not -90 <= p.lat_deg <= 90:
            raise ConfigError(f"scenario.{name}.lat_deg: got {p.lat_deg!r}; expected a latitude in [-90, 90] deg")
        if not -180 <= p.lon_deg <= 180:
            raise ConfigError(f"scenario.{name}.lon_deg: got {p.lon_deg!r}; expected a longitude in [-180, 180] deg")
    _non_negative("scenario.residual_weight", sc.residual_weight)
    if not 0 <= sc.building_shelter <= 1:  # S = 1 - shelter * cover must stay a share in [0, 1]
        raise ConfigError(f"scenario.building_shelter: got {sc.building_shelter!r}; expected a share in [0, 1]")
    if not 1 <= sc.cell_m <= 5000:
        raise ConfigError(f"scenario.cell_m: got {sc.cell_m!r}; expected a grid cell of 1 to 5000 m")
    b = sc.building
    _positive("scenario.building.resolution_m", b.resolution_m)
    _positive("scenario.building.correlation_m", b.correlation_m)
    _non_negative("scenario.building.river_width_m", b.river_width_m)
    if b.rivers < 0:
        raise ConfigError(f"scenario.building.rivers: got {b.rivers!r}; expected a count >= 0")
    for name in (
        "cover_at_max_density",
        "cover_at_min_density",
        "max_cover",
        "open_at_max_density",
        "open_at_min_density",
    ):
        val = getattr(b, name)
        if not 0 <= val <= 1:
            raise ConfigError(f"scenario.building.{name}: got {val!r}; expected a ratio in [0, 1]")
    t = sc.traffic
    for name in ("arterial_aadt", "collector_aadt", "occupancy", "collectors_per_km2_of_urban"):
        _non_negative(f"scenario.traffic.{name}", getattr(t, name))
    _positive("scenario.traffic.speed_kmh", t.speed_kmh)
    for src, conf in (("building", b), ("traffic", t)):
        if conf.source == Source.geotiff and not conf.path:
            raise ConfigError(f"scenario.{src}.path: missing; expected a GeoTIFF path when source is geotiff")
    if sc.monte_carlo.samples < 100:
        raise ConfigError(f"scenario.monte_carlo.samples: got {sc.monte_carlo.samples!r}; expected at least 100")
    for name in (
        "mass_kg",
        "frontal_area_m2",
        "cd_mean",
        "cd_min",
        "speed_mean_mps",
        "height_mean_m",
        "fatality_alpha_per_j",
        "exposed_area_m2_per_kg",
    ):
        _positive(f"vehicle.{name}", getattr(v, name))
    for name in ("cd_sd", "speed_sd_mps", "vs_sd_mps", "height_sd_m", "wind_rayleigh_sigma_mps", "fatality_e0_j"):
        _non_negative(f"vehicle.{name}", getattr(v, name))
    if not v.weight_classes:
        raise ConfigError("vehicle.weight_classes: empty; expected the failure-rate table (paper Table 2)")
    for k, c in enumerate(v.weight_classes):
        _positive(f"vehicle.weight_classes[{k}].max_mass_kg", c.max_mass_kg)
        _positive(f"vehicle.weight_classes[{k}].failure_rate_per_h", c.failure_rate_per_h)
    weight_class_of(v)
    _non_negative("solver.time_weight_per_s", r.time_weight_per_s)
    _positive("solver.sample_step_m", r.sample_step_m)
