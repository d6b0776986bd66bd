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
track_window:              # track loss detection and re-initiation (models/sea/track_window.py)
  enabled: true
  scans: 12                # K: the last 12 scans (12 s)
  restart_margin: 8.0      # the best constant-velocity fit must beat the track's log-likelihood ratio by 8 (e^8)
  restart_support: 8       # ... with inliers in at least 8 of the 12 scans
  refine_passes: 3         # least-squares refits of each hypothesis
  inlier_sigma: 2.5        # the fit's inlier radius 2.5 r_sd_m = 3 m
  max_speed_mps: 10.0      # hypotheses faster than 10 m/s (2x the fastest target) are clutter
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
