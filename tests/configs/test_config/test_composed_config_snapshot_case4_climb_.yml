bands:
  bands_persistence: true
  ca_bands: true
  ca_factor: 0.1
  corrective_region: MID
  horizontal_accel_mps2: 2.0
  horizontal_nmac_ft: 500.0
  kinematic: true
  left_hdir_deg: 180.0
  lookahead_s: 180.0
  max_alt_ft: 50000.0
  max_hs_kt: 700.0
  max_vs_fpm: 6000.0
  min_alt_ft: 100.0
  min_horizontal_recovery_nmi: 0.66
  min_hs_kt: 10.0
  min_vertical_recovery_ft: 450.0
  min_vs_fpm: -6000.0
  persistence_preferred_alt_ft: 250.0
  persistence_preferred_hdir_deg: 15.0
  persistence_preferred_hs_kt: 100.0
  persistence_preferred_vs_fpm: 250.0
  recovery_alt: true
  recovery_hdir: true
  recovery_hs: true
  recovery_stability_time_s: 3.0
  recovery_vs: true
  right_hdir_deg: 180.0
  step_alt_ft: 100.0
  step_hdir_deg: 1.0
  step_hs_kt: 5.0
  step_vs_fpm: 100.0
  turn_rate_deg_s: 3.0
  vertical_accel_g: 0.25
  vertical_nmac_ft: 100.0
  vertical_rate_fpm: 500.0
cache:
  dir: null
  enabled: true
cost:
  conflict_wcs: 4
  lookahead_s: 180.0
  name: thesis
  published:
    case1:
      altitude: 8.70976
      ground_speed: 856538.0
      track: 8.41112
      vertical_speed: 8.61112
    case2:
      altitude: 8.6223
      ground_speed: 8.6223
      track: 8.425
      vertical_speed: 8.6112
    case3:
      altitude: 8.6333
      ground_speed: 9.025
      track: 8.4334
      vertical_speed: 8.6333
    case4:
      altitude: 61.6333
      ground_speed: 8.6333
      track: 8.4362
      vertical_speed: 9.0277
    case5:
      altitude: 8.6333
      ground_speed: 9.0277
      track: 8.4361
      vertical_speed: 8.6333
  rank:
    alt_down: 3.0
    alt_up: 2.0
    gs_down: 4.0
    gs_up: 5.0
    tcas_ra: 2.0
    track_left: 1.0
    track_right: 0.0
    vs_down: 3.0
    vs_up: 2.0
  w_ht: 0.5
  w_rank: 0.1
  w_wcs: 1.0
  wcs_from: manoeuvre
  wcs_until: end
detector:
  alerter_index: 1
  alerters:
  - levels:
    - alerting_time_s: 55.0
      dthr_nmi: 0.66
      early_alerting_time_s: 75.0
      name: Preventive
      region: NONE
      score: 1
      severity: Caution
      table1_early_s: 75.0
      table1_late_s: 20.0
      tcoa_s: 0.0
      tthr_s: 35.0
      zthr_ft: 700.0
    - alerting_time_s: 55.0
      dthr_nmi: 0.66
      early_alerting_time_s: 75.0
      name: Corrective
      region: MID
      score: 2
      severity: Caution
      table1_early_s: 75.0
      table1_late_s: 20.0
      tcoa_s: 0.0
      tthr_s: 35.0
      zthr_ft: 450.0
    - alerting_time_s: 25.0
      dthr_nmi: 0.66
      early_alerting_time_s: 55.0
      name: Warning
      region: NEAR
      score: 3
      severity: Warning
      table1_early_s: 35.0
      table1_late_s: 15.0
      tcoa_s: 0.0
      tthr_s: 35.0
      zthr_ft: 450.0
    name: DWC_Phase_I
  - levels:
    - alerting_time_s: 45.0
      dthr_nmi: 0.2468683
      early_alerting_time_s: 75.0
      name: Preventive
      region: NONE
      score: 1
      severity: Caution
      table1_early_s: null
      table1_late_s: null
      tcoa_s: 0.0
      tthr_s: 0.0
      zthr_ft: 450.0
    - alerting_time_s: 45.0
      dthr_nmi: 0.2468683
      early_alerting_time_s: 75.0
      name: Corrective
      region: MID
      score: 2
      severity: Caution
      table1_early_s: null
      table1_late_s: null
      tcoa_s: 0.0
      tthr_s: 0.0
      zthr_ft: 450.0
    - alerting_time_s: 45.0
      dthr_nmi: 0.2468683
      early_alerting_time_s: 75.0
      name: Warning
      region: NEAR
      score: 3
      severity: Warning
      table1_early_s: null
      table1_late_s: null
      tcoa_s: 0.0
      tthr_s: 0.0
      zthr_ft: 450.0
    name: DWC_Phase_II
  alerting_hysteresis: false
  alerting_m: 2
  alerting_n: 4
  ca: null
  corrective_level: 2
  hysteresis_s: 5.0
  kind: dwc
  lookahead_s: 180.0
  lowc_score: 4
  name: do365
  neighbours:
    method: reach
    thesis_cell_nmi: 5.0
  persistence_s: 4.0
  sum: null
limits:
  memory_gib: 8.0
plot:
  bands_time_s: null
  dpi: 120
  enabled: true
recover:
  hold: until_return
  max_steps: 24
  rejoin_ahead_s: 60.0
  step_s: 5.0
scenario:
  aircraft:
  - id: OWN
    role: ownship
    waypoints:
    - alt_ft: 25000.0
      lat_deg: 36.358989
      lon_deg: 127.4211
      tas_kt: 270.0
      track_deg: 45.0
    - alt_ft: 25000.0
      lat_deg: 37.25893
      lon_deg: 129.0416
      tas_kt: 270.0
      track_deg: 45.0
  - id: INT
    role: intruder
    waypoints:
    - alt_ft: 18000.0
      lat_deg: 36.54889
      lon_deg: 129.1865
      tas_kt: 240.0
      track_deg: 315.0
    - alt_ft: 25000.0
      lat_deg: 36.85774
      lon_deg: 128.3114
      tas_kt: 240.0
      track_deg: 315.0
    - alt_ft: 30000.0
      lat_deg: 37.20762
      lon_deg: 127.292
      tas_kt: 240.0
      track_deg: 315.0
  dt_s: 1.0
  duration_s: null
  kind: air
  max_duration_s: 14400.0
  name: case4_climb
  projection:
    lat_max_deg: 38.633333
    lat_min_deg: 30.0
    lon_max_deg: 133.65
    lon_min_deg: 124.0
  tables:
    costs: 11
    doc: thesis
    label: case4
    waypoints: 10
  title: 'Case 4: cruise vs climbing intruder'
  wind:
    from_deg: 0.0
    speed_kt: 0.0
seed: 0
solver: null
surveillance: null
tcas:
  hmd_filter: true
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
    table3_climb_max_fpm: 2000.0
    table3_maintain_max_fpm: 4400.0
vehicle:
  ceiling_ft: null
  max_accel_mps2: 0.5
  max_bank_deg: 25.0
  max_climb_fpm: null
  max_descent_fpm: null
  name: b788
  openap_type: b788
  v_max_kt: null
  v_min_kt: null
