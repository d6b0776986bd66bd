# Thesis Case 3, obtuse-angle crossing (Table 8).
defaults:
  - schema_air
  - /kind: air
  - _self_

name: case3_obtuse
title: "Case 3: obtuse crossing"
tables: {doc: thesis, label: case3, waypoints: 8, costs: 9}  # thesis Tables 8 and 9
aircraft:
  - id: OWN
    role: ownship
    waypoints:
      - {lat_deg: 36.358989, lon_deg: 127.4211, alt_ft: 25000, track_deg: 45, tas_kt: 270}
      - {lat_deg: 37.25893, lon_deg: 129.0416, alt_ft: 25000, track_deg: 45, tas_kt: 270}
  - id: INT
    role: intruder
    waypoints:
      - {lat_deg: 36.548891, lon_deg: 129.1865, alt_ft: 25000, track_deg: 315, tas_kt: 240}
      - {lat_deg: 37.20762, lon_deg: 127.292, alt_ft: 25000, track_deg: 315, tas_kt: 240}
