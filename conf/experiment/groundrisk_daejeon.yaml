# @package _global_
# UAV ground risk over Daejeon (SPEC B, the 2020 paper): Tables 2-5, Figs. 4-13.
defaults:
  - override /scenario: daejeon_delivery
  - override /vehicle: talon_3p75kg
  - override /solver: risk_route
