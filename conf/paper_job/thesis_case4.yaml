# @package _global_
# experiment=paper job: the thesis' case4 with the DAIDALUS bands resolver (its waypoint and cost tables, figures)
defaults:
  - override /scenario: case4_climb
  - override /solver: daidalus_bands
