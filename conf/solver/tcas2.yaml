# @package _global_
# TCAS II v7.1 as a vertical-only resolver: the thresholds and RA logic of tcas/v71 composed into the
# solver, plus the value stepping of a resolution that still conflicts.
defaults:
  - schema_tcas@solver
  - /tcas@solver: v71
  - override /tcas: null
  - _self_

solver:
  name: tcas2
  kind: tcas2
  step:
    alt_ft: 100.0
    track_deg: 1.0
    gs_kt: 5.0
    vs_fpm: 100.0
    max_steps: 40
