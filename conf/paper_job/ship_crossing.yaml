# @package _global_
# experiment=paper job: the ship paper's crossing encounter (Tables 1-5, its Fig. 12-14 panel, the PDAF validation)
defaults:
  - override /scenario: ship_crossing
