# Active surveillance: the ownship interrogates the intruder's transponder (cooperative: alerter 1).
# Slant range is good and bearing poor (a TCAS-type directional antenna), the altitude is the
# intruder's reply.  Values as commonly stated for TCAS II surveillance (RTCA DO-185B); marked
# assumptions where that standard is not public here.
defaults:
  - schema_surveillance
  - _self_

name: active
kind: active
alerter_index: 1
update_s: 1.0                # DO-185B: one surveillance update a second
latency_s: null             # ADS-B only: the report age of the intruder's own message
range_nmi: 14.0              # DO-185B: at least 14 NM forward
field_of_regard_az_deg: 360
field_of_regard_el_deg: 180
p_detect: 0.9                # assumption
nacp: null
nacv: null
altitude_sd_ft: 29.0         # Mode C replies in 100 ft steps: 100 / sqrt(12)
range_sd_ft: 50.0            # assumption
azimuth_sd_deg: 9.0          # assumption: TCAS bearing error of about 9 deg rms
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
error_tau_s: null
altitude_quantum_ft: null
near_range_nmi: null
p_detect_far: null
tracker:
  accel_sd_h_mps2: 1.0
  accel_sd_v_mps2: 0.5
  confirm_reports: 3
  coast_s: 5.0
