# @package _global_
# DAA safety over the uncorrelated encounter model, one job per batch:
#   python run.py -m experiment=safety_uncor [scenario.n_batches=10] [scenario.n_encounters=10000]
#   python run.py -m experiment=safety_uncor solver.coordination_delay_theta_s=1,2,4   # risk ratio vs ATC delay
#   python run.py -m experiment=safety_uncor solver=pilot_bands solver.delay_s=0,5,10   # the fixed-delay pilot
#   python run.py -m experiment=safety_uncor detector=do365b_sum surveillance=perfect,adsb,radar  # by sensor
#   python run.py -m experiment=safety_uncor solver=unequipped scenario/intruder_equipage=tcas2   # TCAS II alone
#   python run.py -m experiment=safety_uncor hydra/launcher=submitit_slurm  # on a SLURM cluster
# Each job flies its batch (seeds from scenario.seed and the batch index); at the end the sweep dir gets
# safety_metrics.csv|md|tex and the figures over every batch (pipeline.studies.safety; python -m
# pipeline.studies.safety SWEEP_DIR re-runs that step).
defaults:
  - override /scenario: safety_uncor

scenario:
  n_batches: 2

plot:
  enabled: false   # per batch; the sweep's figures are drawn over all batches

hydra:
  sweeper:
    params:
      scenario.batch: range(0,${scenario.n_batches})
  callbacks:
    safety:
      _target_: pipeline.studies.safety.SafetyReport
