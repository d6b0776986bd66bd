# @package _global_
# The groups of a ground scenario (UAV ground risk, docs/models.md B).
defaults:
  - override /vehicle: talon_3p75kg
  - override /detector: null
  - override /solver: risk_route
  - override /bands: null
  - override /tcas: null
  - override /cost: null
  - override /recover: null

scenario:
  kind: ground
  title: ""
