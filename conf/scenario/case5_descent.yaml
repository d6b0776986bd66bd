# Thesis Case 5, cruising ownship vs descending intruder (Table 12).
defaults:
  - schema_air
  - /kind: air
  - _self_

name: case5_descent
title: "Case 5: cruise vs descending intruder"
tables: {doc: thesis, label: case5, waypoints: 12, costs: 13}  # thesis Tables 12 and 13
aircraft:
  - id: OWN
    role: ownship
    waypoints:
      - {lat_deg: 36.358989, lon_deg: 127.4211, alt_ft: 25000, track_deg: 45, tas_kt: 270}
      - {lat_deg: 37.25893, lon_deg: 129.0416, alt_ft: 25000, track_deg: 45, tas_kt: 270}
  - id: INT
    role: intruder
    waypoints:
      - {lat_deg: 36.54889, lon_deg: 129.1865, alt_ft: 30000, track_deg: 315, tas_kt: 240}
      - {lat_deg: 36.85774, lon_deg: 128.3114, alt_ft: 25000, track_deg: 315, tas_kt: 240}
      - {lat_deg: 37.20762, lon_deg: 127.292, alt_ft: 18000, track_deg: 315, tas_kt: 240}
