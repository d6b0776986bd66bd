# @package _global_
# The thesis' resolution tables (Tables 5, 7, 9, 11, 13) for all five cases:
#   python run.py -m experiment=thesis_tables [cost.w_rank=0.05,0.1,0.2] [solver.step.track_deg=1,2,5]
#   [hydra/launcher=joblib]
# Every job writes results/resolution_summary.csv; at the end of the multirun the rows of every job
# (a failed one as a row with its error) are collected into <sweep dir>/thesis_summary.csv
# (also: python -m pipeline.aggregate SWEEP_DIR --table results/resolution_summary.csv).
defaults:
  - override /solver: daidalus_bands

hydra:
  sweeper:
    params:
      scenario: case1_head_on,case2_acute,case3_obtuse,case4_climb,case5_descent
  callbacks:
    summary:
      _target_: pipeline.aggregate.SweepSummary
      table: results/resolution_summary.csv
      out: thesis_summary.csv
