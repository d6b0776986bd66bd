# @package _global_
# experiment=paper job: the thesis' case3 with the DAIDALUS bands resolver (its waypoint and cost tables, figures)
defaults:
  - override /scenario: case3_obtuse
  - override /solver: daidalus_bands
