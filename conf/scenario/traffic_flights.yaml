# @package _global_
# Traffic from a flight-plan CSV (formats/flights.py: id, type, t_start_s, lat_deg, lon_deg, alt_ft, tas_kt,
# one row per waypoint): python run.py scenario=traffic_flights scenario.flights=PATH
defaults:
  - traffic
  - _self_

scenario:
  name: traffic_flights
  title: "Traffic from flight plans"
  flights: null         # required: scenario.flights=PATH
  n_aircraft: null
  density_nmi2: null
  climbing_share: null
  gs_min_kt: null
  gs_max_kt: null
  fl_min: null
  fl_max: null
  vs_min_fpm: null
  vs_max_fpm: null
  record_pairs: true
