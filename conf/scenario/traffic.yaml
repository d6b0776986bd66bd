# @package _global_
# Traffic at scale: every aircraft is ownship and intruder at once, DO-365 DWC over every pair on one clock.
# BlueSky's benchmark traffic (shared/peers/bluesky.md): "busy" = 1 aircraft per 100 nmi^2, "dense" = 20.
defaults:
  - schema_traffic@scenario
  - /kind: traffic
  - _self_

scenario:
  name: traffic
  title: "Traffic"
  flights: null          # a flight-plan CSV instead of the generator: scenario=traffic_flights
  n_aircraft: 1000
  density_nmi2: 100.0
  duration_s: 600.0
  dt_s: 1.0
  detect_every_s: 1.0
  seed: 0
  climbing_share: 0.2
  gs_min_kt: 380.0
  gs_max_kt: 500.0
  fl_min: 300.0
  fl_max: 400.0
  vs_min_fpm: 500.0
  vs_max_fpm: 2500.0
  nmac_horizontal_ft: 500.0
  nmac_vertical_ft: 100.0
  record_pairs: true
