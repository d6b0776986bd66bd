# @package _global_
# experiment=paper job: the ground-risk paper over Daejeon (Tables 1-5, Figs. 4-13)
defaults:
  - override /scenario: daejeon_delivery
