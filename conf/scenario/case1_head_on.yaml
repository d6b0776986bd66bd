# Thesis Case 1, head-on cruise (Table 4): B788 ADS-B route, intruder on the same route reversed.
defaults:
  - schema_air
  - /kind: air
  - _self_

name: case1_head_on
title: "Case 1: head-on cruise"
tables: {doc: thesis, label: case1, waypoints: 4, costs: 5}  # thesis Tables 4 and 5
aircraft:
  - id: OWN
    role: ownship
    waypoints:
      - {lat_deg: 36.62521, lon_deg: 128.3375, alt_ft: 33975, track_deg: 306, tas_kt: 392}
      - {lat_deg: 36.98726, lon_deg: 127.6705, alt_ft: 33975, track_deg: 296, tas_kt: 376}
      - {lat_deg: 37.38015, lon_deg: 126.5976, alt_ft: 33975, track_deg: 295, tas_kt: 371}
      - {lat_deg: 37.40588, lon_deg: 125.8568, alt_ft: 33975, track_deg: 270, tas_kt: 349}
  - id: INT
    role: intruder
    waypoints:
      - {lat_deg: 37.40588, lon_deg: 125.8568, alt_ft: 33975, track_deg: 90, tas_kt: 349}
      - {lat_deg: 37.38015, lon_deg: 126.5976, alt_ft: 33975, track_deg: 115, tas_kt: 371}
      - {lat_deg: 36.98726, lon_deg: 127.6705, alt_ft: 33975, track_deg: 116, tas_kt: 376}
      - {lat_deg: 36.62521, lon_deg: 128.3375, alt_ft: 33975, track_deg: 126, tas_kt: 392}
