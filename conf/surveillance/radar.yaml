# Air-to-air radar on the ownship after RTCA DO-366 (a non-cooperative intruder: alerter 3, DO-365B's
# DWC_Non_Coop: detector=do365b or do365b_sum).  DO-366 is not public here; its field of regard is as
# widely cited (+-110 deg azimuth, +-15 deg elevation), the other values are assumptions.
defaults:
  - schema_surveillance
  - _self_

name: radar
kind: radar
alerter_index: 3
update_s: 1.0                 # assumption: one track update a second
latency_s: null             # ADS-B only: the report age of the intruder's own message
range_nmi: 6.7                # assumption: declaration range for a small intruder
field_of_regard_az_deg: 220   # DO-366 (as cited): +-110 deg about the ownship's track
field_of_regard_el_deg: 30    # DO-366 (as cited): +-15 deg
p_detect: 0.95                # assumption
nacp: null
nacv: null
altitude_sd_ft: null
range_sd_ft: 50.0             # assumption
azimuth_sd_deg: 1.0           # assumption
elevation_sd_deg: 1.0         # assumption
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
