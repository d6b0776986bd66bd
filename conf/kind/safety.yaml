# @package _global_
# The groups of a safety evaluation (DAA judged over encounters sampled from a statistical encounter
# model): the air kind's DWC detector, the ownship's pilot flying the DAIDALUS bands; the tracks' own
# dynamics live in the scenario (scenario.track_limits), so no vehicle group.
defaults:
  - override /vehicle: null
  - override /solver: pilot_degas
  - override /bands: null
  - override /tcas: null
  - override /cost: null
  - override /recover: null
  - override /surveillance: perfect

scenario:
  kind: safety
  title: ""
