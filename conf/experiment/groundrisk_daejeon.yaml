# @package _global_
# UAV ground risk over Daejeon (docs/models.md B, the 2020 paper): Tables 1-5, Figs. 4-13.
defaults:
  - override /scenario: daejeon_delivery
# (the scenario selects the ground kind's vehicle and solver: conf/kind/ground.yaml)
