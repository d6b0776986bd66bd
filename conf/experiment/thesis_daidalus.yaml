# @package _global_
# The thesis' Tables 5-13 under the DAIDALUS-faithful reading: every resolution flown at its band edge
# (DAIDALUS' resolution itself) instead of the shipped 3 value steps beyond it, which fits the thesis'
# costs better (experiment=thesis_interpretation: mean |log10(ours / thesis)| 0.75 against 0.50) but
# loses its Case 1 finding that a return 10 s before the CPA conflicts.
#   python run.py -m experiment=thesis_daidalus
defaults:
  - /experiment/thesis_tables@_global_
  - _self_

solver:
  manoeuvre:
    edge_margin_steps: 0.0
