# @package _global_
# myconf/solver/turn_right.yaml: a solver of your own, in a --config-dir
defaults:
  - schema_plugin@solver
  - /bands@solver: do365a
  - override /bands: null
  - _self_

solver:
  name: turn_right
  kind: plugin
  resolver:
    _target_: my_resolvers.TurnRight   # my_resolvers.py on PYTHONPATH
    degrees: 30
  step: {alt_ft: 100.0, track_deg: 1.0, gs_kt: 5.0, vs_fpm: 100.0, max_steps: 40}
  manoeuvre: {start: first_alert, pilot_delay_s: 0.0, edge_margin_steps: 0.0}
