# @package _global_
# Traffic runs (scenario=traffic): every aircraft that reaches the corrective alert level takes the
# preferred-direction track resolution of its DAIDALUS bands (bands/do365a, kinematic), holds it until it
# has been clear for clear_s, then steers back to its route, aiming rejoin_ahead_s ahead on it.
defaults:
  - schema_traffic_bands@solver
  - /bands@solver.bands: do365a
  - override /bands: null
  - _self_

solver:
  name: traffic_bands
  kind: traffic_bands
  traffic_policy: preferred_track   # the band edge on the preferred side (DAIDALUS' preferred direction)
  clear_s: 10.0                     # below the corrective level this long: return to the route
  rejoin_ahead_s: 60.0              # the return aims at the route position this far ahead
  rejoined_nmi: 0.05                # back on the route within this cross-track distance
  margin_deg: 10.0                  # beyond the band edge on the preferred side (0: the edge itself; see docs/results/traffic.md)
