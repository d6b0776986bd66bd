# @package _global_
# The ground-risk trade-off of the paper's route (City Hall -> Daejeon Station) as a multirun over the
# weight mu (fatalities one second of flight is worth; conf/solver/risk_route.yaml):
#   python run.py -m experiment=groundrisk_pareto [solver.time_weight_per_s=...]
# At the end <sweep>/groundrisk_pareto.csv|md|png: risk and flight time of each mu's route, beside the
# direct path and the paper's two points (Tables 4-5).
defaults:
  - override /scenario: daejeon_delivery

plot:
  enabled: false

hydra:
  sweeper:
    params:
      solver.time_weight_per_s: 1e-14,1e-13,3e-13,1e-12,3e-12,1e-11,3e-11,1e-10,3e-10,1e-9,1e-8
  callbacks:
    pareto:
      _target_: pipeline.studies.ground.ParetoReport
