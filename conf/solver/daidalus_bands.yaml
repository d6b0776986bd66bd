# @package _global_
# Resolutions from DAIDALUS v2.0.4 guidance bands (docs/models.md A5, A6): the band parameters of bands/do365a
# composed into the solver (solver.kinematic=false: instantaneous bands), plus the value stepping of a
# resolution that still conflicts.
defaults:
  - schema_bands@solver
  - /bands@solver: do365a
  - override /bands: null
  - _self_

solver:
  name: daidalus_bands
  kind: daidalus_bands
  step:            # how far a still-conflicting resolution is pushed per re-simulation (docs/models.md A6)
    alt_ft: 100.0
    track_deg: 1.0
    gs_kt: 5.0
    vs_fpm: 100.0
    max_steps: 40
  manoeuvre:       # unpublished in the thesis (experiment=thesis_interpretation sweeps them)
    start: first_alert      # first_alert | first_corrective: the alerted step the band resolution is taken from
    pilot_delay_s: 0.0      # the manoeuvre starts this long after that step (nominal flight until then)
    edge_margin_steps: 3.0  # first value flown: the band edge + this many step increments beyond it; 3: the
                            # reading that fits the thesis' Tables 5-13 best (experiment=thesis_interpretation:
                            # mean |log10(ours/thesis)| 0.50 against 0.75 at the band edge); 0: the band edge
                            # itself, the DAIDALUS resolution (experiment=thesis_daidalus)
