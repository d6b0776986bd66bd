# @package _global_
# The ship-avoidance benchmark: 300 seeded encounters (seeds 0-99 x 1, 2, 3 targets) as one multirun:
#   python run.py -m experiment=ship_benchmark [solver.t_cpa_s=10] [hydra.launcher.n_jobs=2]
# Each job is one scenario=ship_random run; at the end <sweep>/ship_benchmark.csv|md and
# ship_benchmark.png aggregate them (python -m pipeline.studies.ship_benchmark SWEEP_DIR re-runs that step).
defaults:
  - override /scenario: ship_random
  - override /hydra/launcher: joblib

plot:
  enabled: false

hydra:
  launcher:
    n_jobs: 2
  sweeper:
    params:
      scenario.seed: range(0,100)
      scenario.random.n_targets: 1,2,3
  callbacks:
    benchmark:
      _target_: pipeline.studies.ship_benchmark.BenchmarkReport
