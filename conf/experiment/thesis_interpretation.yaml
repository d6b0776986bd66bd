# @package _global_
# The thesis interpretation study (its unpublished choices, scored against Tables 5-13):
#   python run.py -m experiment=thesis_interpretation
# The five cases x what "still in conflict" means (cost.conflict_wcs: 2 corrective, 4 LoWC) x a pilot
# delay (solver.manoeuvre.pilot_delay_s) x band edge or beyond it (edge_margin_steps) x how long the
# resolution is held (recover.hold: until_return / until_clear);
# each job also scores its flights under every F_wcs window (cost.wcs_from x cost.wcs_until,
# results/cost_variants.csv).  At the end <sweep>/thesis_interpretation.csv|md|png ranks the combinations.
defaults:
  - override /solver: daidalus_bands
  - override /hydra/launcher: joblib

plot:
  enabled: false

hydra:
  launcher:
    n_jobs: 2
  sweeper:
    params:
      scenario: case1_head_on,case2_acute,case3_obtuse,case4_climb,case5_descent
      cost.conflict_wcs: 2,4
      solver.manoeuvre.pilot_delay_s: 0,5
      solver.manoeuvre.edge_margin_steps: 0,3
      recover.hold: until_return,until_clear
  # solver.manoeuvre.start (first_alert / first_corrective) is void on the five cases: their first alert
  # is corrective already (add "solver.manoeuvre.start=first_alert,first_corrective" to sweep it too)
  callbacks:
    interpretation:
      _target_: pipeline.studies.thesis.InterpretationReport
