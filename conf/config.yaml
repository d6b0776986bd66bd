# Composed experiment: scenario + vehicle + detector (+ solver).  Units as in the documents.
# The groups below are the air kind's; a sea or ground scenario selects its own kind's groups in its
# defaults list (conf/kind/<kind>.yaml), so the scenario comes after the groups it overrides.
defaults:
  - base_config
  - vehicle: b788
  - detector: do365
  - bands: do365a      # the ownship's guidance bands at the first corrective alert
  - tcas: v71          # TCAS II tables (thesis Tables 2 and 3)
  - solver: null       # resolver: daidalus_bands | tcas2 (air), chosen by the kind for sea / ground
  - cost: thesis
  - recover: rejoin
  - surveillance: null   # the safety kind's sensor and tracker (conf/kind/safety.yaml: perfect)
  - scenario: case1_head_on
  - _self_
  - experiment: null
  - override hydra/sweeper: validating   # hydra_plugins/daa_workbench/sweeper.py: composes + checks every job once

cache:
  enabled: true
  dir: null          # absolute path; null -> <project>/.cache/pipeline; env PIPELINE_CACHE_DIR overrides

seed: 0

limits:
  memory_gib: 8.0    # a run whose largest arrays would need more is refused before it starts (config/budget.py)

plot:
  enabled: true
  dpi: 120
  bands_time_s: null   # air runs: the bands snapshot at this time; null: the first corrective alert

hydra:
  run:
    dir: outputs/runs/${scenario.name}/${now:%Y-%m-%d_%H-%M-%S-%f}_${pid:}   # unique per process
  sweep:
    dir: outputs/multirun/${now:%Y-%m-%d_%H-%M-%S-%f}
    subdir: ${hydra.job.num}_${scenario.name}
  job:
    chdir: false
  callbacks:
    run_dir_lock:  # a single run locks its run dir before Hydra writes .hydra/ into it
      _target_: pipeline.app.RunDirGuard
    job_info:   # .hydra/config.pickle: python run.py --experimental-rerun RUN_DIR/.hydra/config.pickle
      _target_: pipeline.job_pickle.JobInfoPickle
    sweep_check:  # a multirun composes and validates every job before the first one runs
      _target_: pipeline.aggregate.SweepSummary
