# @package _global_
# experiment=paper job: the thesis' case5 with the DAIDALUS bands resolver (its waypoint and cost tables, figures)
defaults:
  - override /scenario: case5_descent
  - override /solver: daidalus_bands
