# @package _global_
# Crossing with the target on the starboard side: own ship gives way (Rules 15/16), paper Fig. 13.
defaults:
  - schema_sea@scenario
  - /kind: sea
  - _self_

scenario:
  name: ship_crossing
  title: "Ship crossing, own ship gives way (Rules 15/16)"
  duration_s: 200.0
  seed: 3
  own: {x_m: -150.0, y_m: 0.0, heading_deg: 0.0, speed_mps: 3.0, waypoints: [{x_m: 150.0, y_m: 0.0}]}
  targets:
    - {id: TS1, x_m: 0.0, y_m: 150.0, heading_deg: 270.0, speed_mps: 3.0}
