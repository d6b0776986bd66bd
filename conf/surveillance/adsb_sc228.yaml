# ADS-B In as RTCA SC-228 models it for DAA safety studies (DO-365 Appendix Q), the values of MIT LL
# DEGAS's SC228_AdsbModel.m (degas-core surveillanceLib/SC228_SensorModels/ADSB) as its ADSB_Block.slx
# uses them: a cooperative intruder (the detector's DWC Phase I alerter).
defaults:
  - schema_surveillance
  - _self_

name: adsb_sc228
kind: adsb
alerter_index: 1
update_s: 1.0                # one report a second (the probabilities below are per second)
latency_s: 0.0               # SC228_AdsbModel: no report age modelled
range_nmi: 20.0              # sns_max_range_ft = 20 NM
field_of_regard_az_deg: 360
field_of_regard_el_deg: 180
p_detect: 0.6315968501       # probOneHit_3sec = 1 - 0.05^(1/3): P(>= 1 report in 3 s) = 0.95 within 10 NM
near_range_nmi: 10.0         # rangeThreshold_ft = 10 NM
p_detect_far: 0.3481864846   # probOneHit_7sec = 1 - 0.05^(1/7): P(>= 1 report in 7 s) = 0.95 beyond
nacp: 7                      # N / E_random_stddev 75.6 m = NACp 7's 185.2 m / 2.4477
nacv: 2                      # N / Edot_random_stddev 1.22 m/s = NACv 2's 3 m/s / 2.4477; its vertical 4.57 m/s bound / 1.96 as the
                             # vertical-rate sigma (white): Appendix Q's Laplacian (Ddot_random_stddev_ftps) is not wired in the block
range_bias_max_ft: null
azimuth_bias_max_deg: null
elevation_bias_max_deg: null
min_range_ft: null
range_offset_ft: null
azimuth_sd_nose_deg: null
nose_half_width_deg: null
azimuth_clip_sigmas: null
field_of_regard_el_tilt_deg: null
altimetry_error: icao_annex10   # usePerfectAlt = false: the TSAA altitude model (ICAO Annex 10 4.4.2.4), intruder and ownship (OwnshipError)
error_tau_s: 300.0           # N_tau_s, E_tau_s, Ndot_tau_s, Edot_tau_s = 300 s (Gauss-Markov)
altitude_sd_ft: 0.0          # D_random_stddev_ft = 0: the altitude as reported, then quantised
altitude_quantum_ft: 25.0    # altQuant_ft = 25
range_sd_ft: null
azimuth_sd_deg: null
elevation_sd_deg: null
tracker:
  accel_sd_h_mps2: 1.0       # assumption: manoeuvre noise of the constant-velocity filter
  accel_sd_v_mps2: 0.5
  confirm_reports: 3
  coast_s: 5.0
