# @package _global_
# Own ship overtaking a slower target on the same course (Rule 13), paper Fig. 14.
defaults:
  - schema_sea@scenario
  - /kind: sea
  - _self_

scenario:
  name: ship_overtaking
  title: "Ship overtaking (Rule 13)"
  duration_s: 240.0
  seed: 3
  own: {x_m: -150.0, y_m: 0.0, heading_deg: 0.0, speed_mps: 3.0, waypoints: [{x_m: 250.0, y_m: 0.0}]}
  targets:
    - {id: TS1, x_m: -90.0, y_m: 0.0, heading_deg: 0.0, speed_mps: 1.2}
