# @package _global_
# The groups of a sea scenario (ship collision avoidance, docs/models.md C); a sea scenario names this kind in its
# defaults list, so the choice is made while composing.  Any group can still be chosen on the command line.
defaults:
  - override /vehicle: usv_abdelaal
  - override /detector: pdaf_radar
  - override /solver: nmpc_colregs
  - override /bands: null
  - override /tcas: null
  - override /cost: null
  - override /recover: null

scenario:
  kind: sea
  title: ""
  own: null              # own ship and targets: in the scenario, or from an Imazu file
  targets: []
  file: null             # Imazu-format CSV; when set, own ship and targets come from it
  case: null
  random: null           # scenario=ship_random: own ship and targets drawn from scenario.seed
  scale_m_per_nm: 25.0   # Imazu geometry scaled to the USV's 15 m thresholds (6 NM -> 150 m)
  speed_mps_per_kn: 0.25 # 12 kn -> 3 m/s; arrival times scale consistently
