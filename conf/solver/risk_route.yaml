# Risk-minimised route on the ground risk map: minimum of risk + time_weight * flight time.
defaults:
  - schema_risk_route
  - _self_

name: risk_route
time_weight_per_s: 1.0e-10   # fatalities one second of flight is worth (the risk/time trade-off)
fully_connected: true
sample_step_m: 1.0
