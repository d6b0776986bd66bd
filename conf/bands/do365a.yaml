# DAIDALUS v2.0.4 guidance bands as configured by DO_365A_no_SUM.conf (docs/models.md A5): ranges, steps,
# kinematics and recovery.  kinematic: false gives DAIDALUS' instantaneous bands.
# The ownship's guidance bands of every air run (figure and results/bands.csv); solver=daidalus_bands
# flies resolutions from the same parameters (composed into solver).
kinematic: true
lookahead_s: 180.0
left_hdir_deg: 180.0
right_hdir_deg: 180.0
min_hs_kt: 10.0
max_hs_kt: 700.0
min_vs_fpm: -6000.0
max_vs_fpm: 6000.0
min_alt_ft: 100.0
max_alt_ft: 50000.0
step_hdir_deg: 1.0
step_hs_kt: 5.0
step_vs_fpm: 100.0
step_alt_ft: 100.0
turn_rate_deg_s: 3.0
horizontal_accel_mps2: 2.0
vertical_accel_g: 0.25
vertical_rate_fpm: 500.0
recovery_hdir: true
recovery_hs: true
recovery_vs: true
recovery_alt: true
min_horizontal_recovery_nmi: 0.66
min_vertical_recovery_ft: 450.0
ca_bands: true
ca_factor: 0.1
horizontal_nmac_ft: 500.0
vertical_nmac_ft: 100.0
recovery_stability_time_s: 3.0
corrective_region: MID
# with alert hysteresis (detector.alerting_hysteresis or replay --hysteresis): DAIDALUS' bands persistence and
# the resolution / preferred-direction persistence (kept within these deltas of the raw resolution)
bands_persistence: true
persistence_preferred_hdir_deg: 15.0
persistence_preferred_hs_kt: 100.0
persistence_preferred_vs_fpm: 250.0
persistence_preferred_alt_ft: 250.0
