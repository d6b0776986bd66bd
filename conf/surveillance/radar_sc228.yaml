# Air-to-air radar as RTCA SC-228 models it for DAA safety studies (DO-365 Appendix Q), the values of
# MIT LL DEGAS's SC228_RadarModel.m (degas-core surveillanceLib/SC228_SensorModels/radar): a
# non-cooperative intruder (alerter 3, DO-365B's DWC_Non_Coop: detector=do365b or do365b_sum).
# Not modelled: its range-rate measurement (sigma 3.0 m/s + 2.4 m/s bias), which our position tracker
# does not take.
defaults:
  - schema_surveillance
  - _self_

name: radar_sc228
kind: radar
alerter_index: 3
update_s: 1.0                 # assumption: one track update a second
latency_s: null             # ADS-B only: the report age of the intruder's own message
range_nmi: 6.7                # assumption (SC228_RadarModel gives no maximum range): a small intruder's declaration range
field_of_regard_az_deg: 220   # sns_for_azimuth_deg = 110 (+-)
field_of_regard_el_deg: 30    # sns_for_elevation_deg = 15 (+-)
p_detect: 1.0                 # SC228_RadarModel: every report inside the field of regard
nacp: null
nacv: null
altitude_sd_ft: null
range_sd_ft: 70.01            # rng_random_stddev = 21.34 m
azimuth_sd_deg: 1.0           # az_random_stddev = 1 deg
elevation_sd_deg: 1.0         # el_random_stddev = 1 deg
range_bias_max_ft: 50.0       # rng_bias_stddev = 15.24 m, drawn as b(2u - 1) in prepareProperties
azimuth_bias_max_deg: 0.5     # az_bias_stddev = 0.5 deg, the same
elevation_bias_max_deg: 0.5   # el_bias_stddev = 0.5 deg, the same
min_range_ft: 4000.0          # RCPR_Mode with RCPR_Range_ft = 4000: no detection closer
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
