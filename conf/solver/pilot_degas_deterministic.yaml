# @package _global_
# DEGAS's operator model in deterministic mode (HeuristicOperatorModelR6.prepareProperties with
# deterministicMode = true): fixed delays 5 s + 11 s (ATC coordination) + 3 s, the minimum-deviation
# turn plus 30 deg, always a turn when one is available.  Its unit test: a manoeuvre 8 s after the
# alert without coordination, 19 s with.
defaults:
  - pilot_degas
  - _self_

solver:
  name: pilot_degas_deterministic
  initial_delay_min_s: 5.0
  initial_delay_mean_s: 0.0
  coordination_delay_min_s: 11.0
  coordination_delay_k: 0.0
  coordination_delay_theta_s: 0.0
  execution_delay_min_s: 3.0
  execution_delay_mean_s: 0.0
  update_min_s:  [12.0, 12.0, 9.0, 6.0, 6.0, 3.0]
  update_mean_s: [12.0, 12.0, 6.0, 3.0, 3.0, 0.0]
  p_follow_min: 1.0
  prob_turn: [[1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]]
  turn_k: 0.0
  turn_theta_deg: 0.0
  turn_offset_deg: 30.0
  prob_left_turn: 1.0
  prob_descend: 0.0
  turn_k_alt: 0.0
  turn_theta_alt_deg: 0.0
  turn_offset_alt_deg: 15.0
  altitude:                    # prepareProperties: altitudeK = altitudeTheta = 0, altitudeOffset = 500
    k: 0.0
    theta_ft: 0.0
    offset_ft: 500.0
