# @package _global_
# experiment=paper job: the thesis' case2 with the DAIDALUS bands resolver (its waypoint and cost tables, figures)
defaults:
  - override /scenario: case2_acute
  - override /solver: daidalus_bands
