# @package _global_
# The groups of a traffic scenario (traffic-scale fast-time simulation, DAA for every aircraft): the air
# kind's DWC detector, a mix of OpenAP types as the vehicle group; no bands, TCAS table or resolver.
defaults:
  - override /vehicle: traffic_mix
  - override /bands: null
  - override /tcas: null
  - override /cost: null
  - override /recover: null

scenario:
  kind: traffic
  title: ""
