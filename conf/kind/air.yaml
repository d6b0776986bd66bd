# @package _global_
# The air kind (docs/models.md A): its groups are the primary defaults of conf/config.yaml; these are the values
# every air scenario starts from (a scenario file overrides any of them).
scenario:
  kind: air
  title: ""
  tables: null          # {doc, label, waypoints, costs}: the document tables this scenario reproduces
  dt_s: 1.0
  duration_s: null      # null: until every aircraft has finished its route
  max_duration_s: 14400.0
  wind: {speed_kt: 0.0, from_deg: 0.0}  # constant wind; with speed > 0 the bands are heading / airspeed
  projection:           # Lambert conformal conic over this box (the Incheon FIR)
    lat_min_deg: 30.0
    lat_max_deg: 38.633333
    lon_min_deg: 124.0
    lon_max_deg: 133.65
