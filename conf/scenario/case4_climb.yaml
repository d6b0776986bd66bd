# Thesis Case 4, cruising ownship vs climbing intruder (Table 10).
defaults:
  - schema_air
  - /kind: air
  - _self_

name: case4_climb
title: "Case 4: cruise vs climbing intruder"
tables: {doc: thesis, label: case4, waypoints: 10, costs: 11}  # thesis Tables 10 and 11
aircraft:
  - id: OWN
    role: ownship
    waypoints:
      - {lat_deg: 36.358989, lon_deg: 127.4211, alt_ft: 25000, track_deg: 45, tas_kt: 270}
      - {lat_deg: 37.25893, lon_deg: 129.0416, alt_ft: 25000, track_deg: 45, tas_kt: 270}
  - id: INT
    role: intruder
    waypoints:
      - {lat_deg: 36.54889, lon_deg: 129.1865, alt_ft: 18000, track_deg: 315, tas_kt: 240}
      - {lat_deg: 36.85774, lon_deg: 128.3114, alt_ft: 25000, track_deg: 315, tas_kt: 240}
      - {lat_deg: 37.20762, lon_deg: 127.292, alt_ft: 30000, track_deg: 315, tas_kt: 240}
