# Radar detections in Poisson clutter tracked by one PDAF per target (paper Tables 3 and 5).
defaults:
  - schema_radar
  - _self_

name: pdaf_radar
period_s: 1.0
p_detect: 0.95
p_gate: 0.99
gate_gamma: 9.21
clutter_density: 0.01      # Table 5 lambda
clutter_half_width_m: 15.0
clutter_center: measurement   # measurement | truth (ambiguous in the paper)
r_sd_m: 1.2                # R = diag(1.2^2, 1.2^2)
accel_sd_mps2: 0.1         # Q = G diag(0.1^2, 0.1^2) G^T
q_factor: 1.0              # no factor 10 in the full simulation (Table 5)
p0: 0.1
validation:                # Table 3: the PDAF validation run (Tables 3 and 4)
  ts_s: 1.0
  steps: 50
  x0: [0.0, -50.0, 0.0, 2.0]
  p0: 0.1
  accel_sd_mps2: 0.1
  q_factor: 10.0           # the factor 10 belongs to the validation only
  r_sd_m: 10.0
  p_detect: 0.95
  p_gate: 0.99
  gate_gamma: 9.21
  clutter_density: 0.05
  clutter_half_width_m: 15.0
  clutter_center: measurement
  truth_process_noise: true
  runs: 200
  base_seed: 20240601
