# The DAA sees the true states: no sensor, no tracker (the safety results before surveillance models).
defaults:
  - schema_surveillance
  - _self_

name: perfect
kind: perfect
alerter_index: 1              # the detector's first (cooperative) alerter: the safety kind's sensor names it
update_s: null
latency_s: null
range_nmi: null
field_of_regard_az_deg: null
field_of_regard_el_deg: null
p_detect: null
nacp: null
nacv: null
altitude_sd_ft: null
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
error_tau_s: null
altitude_quantum_ft: null
near_range_nmi: null
p_detect_far: null
tracker: null
