hmd_filter: true
kind: tcas2
levels:
- alim_ft: 0.0
  alt_max_ft: 0.0
  dmod_ra_nmi: 0.0
  dmod_ta_nmi: 0.0
  hmd_ra_ft: 0.0
  sl: 1
  tau_ra_s: 0.0
  tau_ta_s: 0.0
  zthr_ra_ft: 0.0
  zthr_ta_ft: 0.0
- alim_ft: 0.0
  alt_max_ft: 1000.0
  dmod_ra_nmi: 0.0
  dmod_ta_nmi: 0.3
  hmd_ra_ft: 0.0
  sl: 2
  tau_ra_s: 0.0
  tau_ta_s: 20.0
  zthr_ra_ft: 0.0
  zthr_ta_ft: 850.0
- alim_ft: 300.0
  alt_max_ft: 2350.0
  dmod_ra_nmi: 0.2
  dmod_ta_nmi: 0.33
  hmd_ra_ft: 1215.0
  sl: 3
  tau_ra_s: 15.0
  tau_ta_s: 25.0
  zthr_ra_ft: 600.0
  zthr_ta_ft: 850.0
- alim_ft: 300.0
  alt_max_ft: 5000.0
  dmod_ra_nmi: 0.35
  dmod_ta_nmi: 0.48
  hmd_ra_ft: 2126.0
  sl: 4
  tau_ra_s: 20.0
  tau_ta_s: 30.0
  zthr_ra_ft: 600.0
  zthr_ta_ft: 850.0
- alim_ft: 350.0
  alt_max_ft: 10000.0
  dmod_ra_nmi: 0.55
  dmod_ta_nmi: 0.75
  hmd_ra_ft: 3342.0
  sl: 5
  tau_ra_s: 25.0
  tau_ta_s: 40.0
  zthr_ra_ft: 600.0
  zthr_ta_ft: 850.0
- alim_ft: 400.0
  alt_max_ft: 20000.0
  dmod_ra_nmi: 0.8
  dmod_ta_nmi: 1.0
  hmd_ra_ft: 4861.0
  sl: 6
  tau_ra_s: 30.0
  tau_ta_s: 45.0
  zthr_ra_ft: 600.0
  zthr_ta_ft: 850.0
- alim_ft: 600.0
  alt_max_ft: 42000.0
  dmod_ra_nmi: 1.1
  dmod_ta_nmi: 1.3
  hmd_ra_ft: 6683.0
  sl: 7
  tau_ra_s: 35.0
  tau_ta_s: 48.0
  zthr_ra_ft: 700.0
  zthr_ta_ft: 850.0
- alim_ft: 700.0
  alt_max_ft: .inf
  dmod_ra_nmi: 1.1
  dmod_ta_nmi: 1.3
  hmd_ra_ft: 6683.0
  sl: 8
  tau_ra_s: 35.0
  tau_ta_s: 48.0
  zthr_ra_ft: 800.0
  zthr_ta_ft: 1200.0
lookahead_s: 60.0
name: tcas2
ra:
  accel_change_g: 0.35
  accel_initial_g: 0.25
  delay_change_s: 2.5
  delay_initial_s: 5.0
  descend_inhibit_ft: 1100.0
  increase_rate_fpm: 2500.0
  limits_fpm:
  - 2000.0
  - 1000.0
  - 500.0
  - 0.0
  max_reversals: 1
  rate_fpm: 1500.0
step:
  alt_ft: 100.0
  gs_kt: 5.0
  max_steps: 40
  track_deg: 1.0
  vs_fpm: 100.0
