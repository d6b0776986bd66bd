# Active surveillance as RTCA SC-228 models it for DAA safety studies (DO-365 Appendix Q): the
# values of MIT LL DEGAS's SC228_ActiveSurveillanceModel.m (degas-core surveillanceLib/
# SC228_SensorModels/AST) for a Mode S intruder (intruder_mode = 0), as ActiveSurveillance_Block.slx
# wires them: a cooperative intruder (the detector's DWC Phase I alerter).  Not modelled: Mode C
# (directional ranges 20.6 / 14.3 / 8.0 NM, a 250 ft range offset, 100 ft altitudes, P 0.90).
defaults:
  - schema_surveillance
  - _self_

name: active_sc228
kind: active
alerter_index: 1
update_s: 1.0                 # 1 Hz while the block's tau <= tauThreshold_sec = 60 -- its tau, (r - 9/r) / max(6, -rdot)
                              # with r in NM and rdot in kt, is in hours, so the 5-s rate never engages
latency_s: null             # ADS-B only: the report age of the intruder's own message
range_nmi: 15.6               # Mode S: sns_max_front / side / rear_range_ft = 15.6 NM
field_of_regard_az_deg: 360
field_of_regard_el_deg: 35    # FOR_elev_min_deg = -15, FOR_elev_max_deg = 20, the elevation positive downwards:
field_of_regard_el_tilt_deg: -2.5  # 15 deg above the horizon to 20 deg below
p_detect: 0.95                # Mode S: probDetect = 1 - 0.05^(1/10) a decisecond, valid if any of 10: 0.95 a second
nacp: null
nacv: null
altitude_sd_ft: 0.0           # alt_random_stddev_ft = 0: the altitude as the transponder replies it
altitude_quantum_ft: 25.0     # Mode S: altQuant_ft = 25
altimetry_error: icao_annex10 # the TSAA altitude model in the altitude path (ICAO Annex 10 4.4.2.4)
range_sd_ft: 50.0             # rng_random_stddev_ft = 15.24 m
error_tau_s: 1.0              # rng_tau_s = 1 (coloured noise)
range_bias_max_ft: null       # Mode S: rng_bias_ft = 125 ft fixed instead of a draw
range_offset_ft: 125.0        # (its reported range variance counts rng_bias_stddev_ft = 38.1 m = 125 ft)
azimuth_sd_deg: 15.0          # bearing_Sigma_deg outside the nose sector
azimuth_sd_nose_deg: 9.0      # bearing_Sigma_deg = 9 for a relative bearing in [-10, 10) deg
nose_half_width_deg: 10.0     # bearing_Breakpoints_deg (-10, 10): the lookup is on the relative bearing
azimuth_clip_sigmas: 3.0      # bearing_Max_deg = 27 of 9, 45 of 15
azimuth_bias_max_deg: null    # psi_bias_stddev_rad = 0
elevation_sd_deg: null
elevation_bias_max_deg: null
min_range_ft: null
near_range_nmi: null
p_detect_far: null
tracker:
  accel_sd_h_mps2: 1.0        # assumption: manoeuvre noise of the constant-velocity filter
  accel_sd_v_mps2: 0.5
  confirm_reports: 3
  coast_s: 5.0
