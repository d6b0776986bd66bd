bands: null
cache:
  dir: null
  enabled: true
cost: null
detector: null
limits:
  memory_gib: 8.0
plot:
  bands_time_s: null
  dpi: 120
  enabled: true
recover: null
scenario:
  building:
    correlation_m: 300.0
    cover_at_max_density: 0.6
    cover_at_min_density: 0.05
    max_cover: 0.9
    open_at_max_density: 0.3
    open_at_min_density: 0.9
    path: null
    resolution_m: 100.0
    river_width_m: 200.0
    rivers: 3
    seed: 11
    source: synthetic
  building_shelter: 1.0
  cell_m: 20.0
  census_year: 2020
  crs: EPSG:5179
  goal:
    lat_deg: 36.33237
    lon_deg: 127.43429
  kind: ground
  monte_carlo:
    kernel_half_width_m: null
    model: casex
    samples: 200000
    seed: 7
  name: daejeon_delivery
  population_path: null
  region: Daejeon
  residual_weight: 0.02
  start:
    lat_deg: 36.35041
    lon_deg: 127.38483
  title: 'Daejeon: City Hall to Daejeon Station'
  traffic:
    arterial_aadt: 60000.0
    arterials: 14
    collector_aadt: 15000.0
    collectors_per_km2_of_urban: 0.6
    occupancy: 1.3
    path: null
    seed: 12
    source: synthetic
    speed_kmh: 40.0
seed: 0
solver:
  fully_connected: true
  name: risk_route
  sample_step_m: 1.0
  time_weight_per_s: 1.0e-10
surveillance: null
tcas: null
vehicle:
  cd_mean: 0.9
  cd_min: 0.05
  cd_sd: 0.2
  exposed_area_m2_per_kg: 0.220464
  fatality_alpha_per_j: 0.0397
  fatality_e0_j: 110.0
  frontal_area_m2: 0.1
  height_mean_m: 50.0
  height_sd_m: 5.0
  mass_kg: 3.75
  name: talon_3p75kg
  speed_mean_mps: 18.0
  speed_sd_mps: 2.5
  vs_mean_mps: 0.0
  vs_sd_mps: 1.0
  weight_class: null
  weight_classes:
  - failure_rate_per_h: 0.01
    max_mass_kg: 0.25
    name: Micro
  - failure_rate_per_h: 0.001
    max_mass_kg: 2.0
    name: Mini
  - failure_rate_per_h: 0.0001
    max_mass_kg: 9.5
    name: Limited
  - failure_rate_per_h: 1.0e-05
    max_mass_kg: 25.0
    name: Bantam
  wind_rayleigh_sigma_mps: 1.32565655311
