# ADS-B In: the intruder broadcasts its own GNSS position and velocity (a cooperative intruder: the
# detector's DWC Phase I alerter).  Errors from the NACp / NACv categories (RTCA DO-260B tables); the
# other values are assumptions where the standard leaves them to the installation.
defaults:
  - schema_surveillance
  - _self_

name: adsb
kind: adsb
alerter_index: 1
update_s: 1.0                # DO-260B: airborne position and velocity messages at about 2 Hz; one report a second kept
latency_s: 0.6               # assumption: uncompensated latency (report age), within DO-260B / DO-317B budgets
range_nmi: 20.0              # assumption: air-to-air reception range
field_of_regard_az_deg: 360  # an omnidirectional receiver
field_of_regard_el_deg: 180
p_detect: 0.95               # assumption: share of due reports received
nacp: 8                      # 95 % bound 92.6 m (0.05 NM); assumption: a typical certified GNSS source
nacv: 1                      # 95 % bound 10 m/s horizontally, 15.24 m/s vertically
altitude_sd_ft: 25.0         # assumption: 25 ft pressure-altitude reporting and its source error
range_sd_ft: null
azimuth_sd_deg: null
elevation_sd_deg: null
range_bias_max_ft: null
azimuth_bias_max_deg: null
elevation_bias_max_deg: null
min_range_ft: null
range_offset_ft: null
azimuth_sd_nose_deg: null
nose_half_width_deg: null
azimuth_clip_sigmas: null
field_of_regard_el_tilt_deg: null
altimetry_error: null
error_tau_s: null           # white errors, drawn anew at every report
altitude_quantum_ft: null
near_range_nmi: null
p_detect_far: null
tracker:
  accel_sd_h_mps2: 1.0       # assumption: manoeuvre noise of the constant-velocity filter
  accel_sd_v_mps2: 0.5
  confirm_reports: 3
  coast_s: 5.0
