# @package _global_
# experiment=paper job: the thesis' case1 with the DAIDALUS bands resolver (its waypoint and cost tables, figures)
defaults:
  - override /scenario: case1_head_on
  - override /solver: daidalus_bands
