# @package _global_
# Safety runs (scenario=safety_uncor): DEGAS's stochastic UAS operator model (MIT LL degas-pilotmodel,
# HeuristicOperatorModelR6.m, R6 defaults) flying the DAIDALUS bands (bands/do365a); models.air.safety.pilot.
# Deterministic timing (8 s / 19 s): solver=pilot_degas_deterministic.  The fixed-delay pilot: solver=pilot_bands.
defaults:
  - schema_pilot_degas@solver
  - /bands@solver.bands: do365a
  - override /bands: null
  - _self_

solver:
  name: pilot_degas
  kind: pilot_degas
  responds: true               # the ownship flies its DAA's guidance (false: solver=unequipped)
  level: 2                     # corrective alert (DAIDALUS numbering) calls for the response
  coordination_below_level: 3  # preventive and corrective alerts coordinated with ATC; warnings act at once (DO-365 procedure; assumption)
  initial_delay_min_s: 0.0     # initialDelayMin
  initial_delay_mean_s: 5.0    # initialDelayMu (exponential)
  coordination_delay_min_s: 0.0   # coordDelayMin
  coordination_delay_k: 5.5       # coordDelayK (gamma shape)
  coordination_delay_theta_s: 2.0 # coordDelayTheta (gamma scale)
  execution_delay_min_s: 0.0   # executionDelayMin
  execution_delay_mean_s: 3.0  # executionDelayMu (exponential)
  #               none, prox, prev, corr, warn, violation
  update_min_s:  [12.0, 12.0, 9.0, 6.0, 6.0, 0.0]    # minUpdateTimes
  update_mean_s: [12.0, 12.0, 6.0, 3.0, 3.0, 3.0]    # meanUpdateTimes (exponential)
  by_alert_level: true         # R6's choice: each option's alert level weighs (getMinimumTurns, chooseMinimumManeuver,
                               # chooseBetweenHorzAndVert); false: only the conflict-free band edges, a turn when preferred
  p_follow_min: 0.8            # probFollowMinDev
  prob_left_turn: 0.6          # probLeftTurn: a left turn when the two sides give no choice
  prob_descend: 0.5            # probDescend: a descent when the two vertical options give no choice
  max_relative_turn_deg: 40.0  # maxRelativeHdg
  prob_turn:                   # probTurn, indexed as uas_pilot_model_r6.slx's lookups index it: rows by the ownship's
    - [0.5, 1.0, 1.0]          # maximum vertical rate (0, <= 1000 ft/min, above), columns by its maximum turn rate (0, <= 2 deg/s, above)
    - [0.0, 0.5, 0.65]
    - [0.0, 0.5, 0.4]
  turn_k: 6.21                 # turnK: turn beyond the minimum, Gamma(k, theta) + offset
  turn_theta_deg: 9.67         # turnTheta
  turn_offset_deg: -30.0       # turnOffset
  turn_k_alt: 6.21             # turnK_alt for a turn that does not follow the minimum: 6.21, not the property's 5.47,
                               # because R6's constructor defaults the parameter to obj.turnK (addOptional(p, 'turnK_alt', obj.turnK))
  turn_theta_alt_deg: 8.25     # turnTheta_alt
  turn_offset_alt_deg: -30.0   # turnOffset_alt
  vs_margin_fpm: null          # with dimension vs only (300: beyond a vertical-speed band's edge, not R6's)
  dimensions: [hdir, alt]      # turns and R6's altitude targets (vs: a vertical-speed band edge instead, solver.altitude=null)
  heading_bin_deg: 5.0         # User's Guide V6, release 5.0: "horizontal maneuvers discretized into 5 deg heading bins"
  altitude:                    # R6's vertical manoeuvre: getMinimumAltitudes on the altitude bands (pairs 500 ft apart)
    k: 9.73                    # altitudeK
    theta_ft: 207.98           # altitudeTheta
    offset_ft: -1500.0         # altitudeOffset
    bin_ft: 100.0              # release 5.0: "vertical maneuvers discretized into 100-ft altitude bins"
    floor_ft: 500.0            # release 6.0: "safeguards against descent to altitudes less than 500 feet"
    rate_fpm: 500.0            # desiredVertRate_ftpm
  clear_s: 4.0                 # alertHoldTime: below the trigger this long, and the return itself clear, then back
  alert_filter:                # what the pilot sees: DAAEncounterClass.m runs the alert through MofNFilter, then HysteresisFilter
    samples: 4                 # MofNFilter numSamples
    upgrade: 2                 # numSamplesUp
    downgrade: 2               # numSamplesDown
    hold_s: 4                  # HysteresisFilter signalHoldTime (samples of the 1 Hz logic)
  bands:                       # the bands' persistence acts only with the detector's alert hysteresis, which the safety kind has not
    bands_persistence: false
    persistence_preferred_hdir_deg: null
    persistence_preferred_hs_kt: null
    persistence_preferred_vs_fpm: null
    persistence_preferred_alt_ft: null
