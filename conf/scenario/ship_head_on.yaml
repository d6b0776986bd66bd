# @package _global_
# Head-on (Rule 14), paper Fig. 12.  The paper gives no coordinates; these are ours (x north, y east, m).
defaults:
  - schema_sea@scenario
  - /kind: sea
  - _self_

scenario:
  name: ship_head_on
  title: "Ship head-on (Rule 14)"
  duration_s: 200.0
  seed: 3
  own: {x_m: -150.0, y_m: 0.0, heading_deg: 0.0, speed_mps: 3.0, waypoints: [{x_m: 150.0, y_m: 0.0}]}
  targets:
    - {id: TS1, x_m: 150.0, y_m: 0.0, heading_deg: 180.0, speed_mps: 3.0}
