# myconf/scenario/my_cross.yaml   (python run.py --config-dir myconf scenario=my_cross)
# Two airliners at FL300 crossing at right angles over the same point at about the same time.
defaults:
  - schema_air       # types and checks of an air scenario
  - /kind: air       # the air kind's starting values (step, projection box, ...)
  - _self_
name: my_cross
title: "My crossing"
aircraft:
  - id: OWN
    role: ownship
    waypoints:
      - {lat_deg: 36.5, lon_deg: 127.0, alt_ft: 30000, track_deg: 90, tas_kt: 450}
      - {lat_deg: 36.5, lon_deg: 128.5, alt_ft: 30000, track_deg: 90, tas_kt: 450}
  - id: INT
    role: intruder
    waypoints:
      - {lat_deg: 35.94, lon_deg: 127.75, alt_ft: 30000, track_deg: 0, tas_kt: 420}
      - {lat_deg: 37.1, lon_deg: 127.75, alt_ft: 30000, track_deg: 0, tas_kt: 420}
