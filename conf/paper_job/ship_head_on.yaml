# @package _global_
# experiment=paper job: the ship paper's head_on encounter (Tables 1-5, its Fig. 12-14 panel, the PDAF validation)
defaults:
  - override /scenario: ship_head_on
