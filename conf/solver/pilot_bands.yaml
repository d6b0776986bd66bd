# @package _global_
# Safety runs (scenario=safety_uncor): the ownship's pilot flies the preferred-direction track
# resolution of the DAIDALUS bands (bands/do365a) delay_s after the first alert at `level`, holds it
# (asking again while alerted when the held track would alert itself), and returns to the track once
# below `level` for clear_s (models.air.safety.flights).
defaults:
  - schema_pilot_bands@solver
  - /bands@solver.bands: do365a
  - override /bands: null
  - _self_

solver:
  name: pilot_bands
  kind: pilot_bands
  delay_s: 5.0       # corrective alert -> manoeuvre (sweep it: solver.delay_s=0,5,10,15)
  level: 2           # corrective (the fixed-delay pilot; the default pilot is solver=pilot_degas)
  clear_s: 10.0
  dimension: hdir    # the track resolution on the preferred side; vs: the vertical-speed resolution
  margin_deg: 10.0   # beyond a track band's edge (0: the edge itself, which grazes the volume; as solver=traffic_bands)
  vs_margin_fpm: 300.0   # beyond a vertical-speed band's edge
  bands:                       # the bands' persistence acts only with the detector's alert hysteresis, which the safety kind has not
    bands_persistence: false
    persistence_preferred_hdir_deg: null
    persistence_preferred_hs_kt: null
    persistence_preferred_vs_fpm: null
    persistence_preferred_alt_ft: null
