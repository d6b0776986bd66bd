# Composed experiment: scenario + vehicle + detector (+ solver).  Units as in the documents.
# Other kinds come as experiments, e.g. experiment=groundrisk_daejeon.
defaults:
  - base_config
  - scenario: case1_head_on
  - vehicle: b788
  - detector: do365
  - solver: null
  - cost: thesis
  - _self_
  - experiment: null

recover:               # return to the route after a resolution (SPEC A6)
  step_s: 5.0          # return-time search step around the CPA
  max_steps: 24        # search bound in each direction
  rejoin_ahead_s: 60.0 # the rejoin waypoint is the route position this long after the return starts

cache:
  enabled: true
  dir: null          # absolute path; null -> <project>/.cache/pipeline; env PIPELINE_CACHE_DIR overrides

seed: 0

plot:
  enabled: true
  dpi: 120

hydra:
  run:
    dir: outputs/runs/${scenario.name}/${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: outputs/multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}_${scenario.name}
  job:
    chdir: false
  callbacks:
    sweep_check:  # a multirun composes and validates every job before the first one runs
      _target_: pipeline.aggregate.SweepSummary
