bands: null
cache:
  dir: null
  enabled: true
cost: null
detector:
  alerter_index: null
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
  alerting_m: null
  alerting_n: null
  ca: null
  corrective_level: 2
  hysteresis_s: null
  kind: dwc
  lookahead_s: 180.0
  lowc_score: null
  name: do365
  neighbours: null
  persistence_s: null
  sum: null
limits:
  memory_gib: 8.0
plot:
  bands_time_s: null
  dpi: 120
  enabled: true
recover: null
scenario:
  airspace_class: 4
  altimetry: null
  altitude_layers_ft: null
  batch: 0
  conditioning: current
  dirichlet_alpha: 0.0
  duration_s: 180
  geographic_domain: 1
  intruder_equipage:
    name: tcas2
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
      lookahead_s: null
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
        table3_climb_max_fpm: null
        table3_maintain_max_fpm: null
  intruder_model: uncor_1200code_v2p1
  kind: safety
  n_batches: 1
  n_bootstrap: 2000
  n_encounters: 1000
  name: safety_uncor
  nmac_horizontal_ft: 500.0
  nmac_vertical_ft: 100.0
  own_profile: null
  ownship:
    altitude_layers_ft: null
    horizontal_accel_mps2: null
    max_bank_deg: null
    max_climb_fpm: null
    max_descent_fpm: null
    max_speed_kt: null
    min_speed_kt: null
    model: null
    name: manned
    sample_by_duration: false
    trajectories: null
    turn_rate_deg_s: null
    vertical_accel_g: null
  pairing:
    chunk: 4000
    hmd:
      edges_ft:
      - -18240.0
      - -1500.0
      - -500.0
      - 0.0
      - 500.0
      - 1500.0
      - 18240.0
      max_ft: 18240.0
      proportions:
      - 0.6666667
      - 0.8
      - 1.0
      - 1.0
      - 0.8
      - 0.6666667
    max_candidates_per_encounter: 200
    min_start_horizontal_nmi: 1.5
    min_start_vertical_ft: 800.0
    proposal: importance
    reject_placement_miss: false
    tca_s: 150
    vmd:
      edges_ft:
      - -1500.0
      - -500.0
      - -100.0
      - 0.0
      - 100.0
      - 500.0
      - 1500.0
      max_ft: 1500.0
      proportions:
      - 0.5
      - 0.6666667
      - 1.0
      - 1.0
      - 0.6666667
      - 0.5
  seed: 0
  title: Uncorrelated encounters (MIT LL v2.1)
  track_limits:
    max_accel_kt_s: 2.0
    max_bank_deg: 30.0
    max_climb_fpm: 3000.0
    max_descent_fpm: 3000.0
    max_speed_kt: 300.0
    min_speed_kt: 30.0
seed: 0
solver:
  alert_filter:
    downgrade: 2
    hold_s: 4
    samples: 4
    upgrade: 2
  altitude:
    bin_ft: 100.0
    floor_ft: 500.0
    k: 9.73
    offset_ft: -1500.0
    rate_fpm: 500.0
    theta_ft: 207.98
  bands:
    bands_persistence: false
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
    persistence_preferred_alt_ft: null
    persistence_preferred_hdir_deg: null
    persistence_preferred_hs_kt: null
    persistence_preferred_vs_fpm: null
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
  by_alert_level: true
  clear_s: 4.0
  coordination_below_level: 3
  coordination_delay_k: 5.5
  coordination_delay_min_s: 0.0
  coordination_delay_theta_s: 2.0
  dimensions:
  - hdir
  - alt
  execution_delay_mean_s: 3.0
  execution_delay_min_s: 0.0
  heading_bin_deg: 5.0
  initial_delay_mean_s: 5.0
  initial_delay_min_s: 0.0
  kind: pilot_degas
  level: 2
  max_relative_turn_deg: 40.0
  name: pilot_degas
  p_follow_min: 0.8
  prob_descend: 0.5
  prob_left_turn: 0.6
  prob_turn:
  - - 0.5
    - 1.0
    - 1.0
  - - 0.0
    - 0.5
    - 0.65
  - - 0.0
    - 0.5
    - 0.4
  responds: true
  turn_k: 6.21
  turn_k_alt: 6.21
  turn_offset_alt_deg: -30.0
  turn_offset_deg: -30.0
  turn_theta_alt_deg: 8.25
  turn_theta_deg: 9.67
  update_mean_s:
  - 12.0
  - 12.0
  - 6.0
  - 3.0
  - 3.0
  - 3.0
  update_min_s:
  - 12.0
  - 12.0
  - 9.0
  - 6.0
  - 6.0
  - 0.0
  vs_margin_fpm: null
surveillance:
  alerter_index: 1
  altimetry_error: null
  altitude_quantum_ft: null
  altitude_sd_ft: null
  azimuth_bias_max_deg: null
  azimuth_clip_sigmas: null
  azimuth_sd_deg: null
  azimuth_sd_nose_deg: null
  elevation_bias_max_deg: null
  elevation_sd_deg: null
  error_tau_s: null
  field_of_regard_az_deg: null
  field_of_regard_el_deg: null
  field_of_regard_el_tilt_deg: null
  kind: perfect
  latency_s: null
  min_range_ft: null
  nacp: null
  nacv: null
  name: perfect
  near_range_nmi: null
  nose_half_width_deg: null
  p_detect: null
  p_detect_far: null
  range_bias_max_ft: null
  range_nmi: null
  range_offset_ft: null
  range_sd_ft: null
  tracker: null
  update_s: null
tcas: null
vehicle: null
