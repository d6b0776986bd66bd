# Thesis Case 2, acute-angle crossing (Table 6).
defaults:
  - schema_air
  - /kind: air
  - _self_

name: case2_acute
title: "Case 2: acute crossing"
tables: {doc: thesis, label: case2, waypoints: 6, costs: 7}  # thesis Tables 6 and 7
aircraft:
  - id: OWN
    role: ownship
    waypoints:
      - {lat_deg: 36.35899, lon_deg: 127.4211, alt_ft: 25000, track_deg: 45, tas_kt: 255}
      - {lat_deg: 37.25893, lon_deg: 129.0416, alt_ft: 25000, track_deg: 45, tas_kt: 255}
  - id: INT
    role: intruder
    waypoints:
      - {lat_deg: 36.12763, lon_deg: 128.1057, alt_ft: 25000, track_deg: 0, tas_kt: 240}
      - {lat_deg: 37.47199, lon_deg: 128.0404, alt_ft: 25000, track_deg: 0, tas_kt: 240}
