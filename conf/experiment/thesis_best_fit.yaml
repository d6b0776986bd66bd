# @package _global_
# The thesis' Tables 5-13 under the reading that fits them best in experiment=thesis_interpretation
# (mean |log10(ours / thesis)| 0.50 against 0.75 for the shipped, DAIDALUS-faithful reading): the same
# resolutions flown 3 value steps beyond the band edge (3 deg, 15 kt, 300 fpm, 300 ft).
#   python run.py -m experiment=thesis_best_fit
defaults:
  - /experiment/thesis_tables@_global_
  - _self_

solver:
  manoeuvre:
    edge_margin_steps: 3.0
