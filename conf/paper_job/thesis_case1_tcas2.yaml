# @package _global_
# experiment=paper job: the thesis' Case 1 with the TCAS II RA (the RA's vertical profile, thesis Figs. 13-17)
defaults:
  - override /scenario: case1_head_on
  - override /solver: tcas2
