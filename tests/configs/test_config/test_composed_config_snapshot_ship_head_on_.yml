bands: null
cache:
  dir: null
  enabled: true
cost: null
detector:
  accel_sd_mps2: 0.1
  clutter_center: measurement
  clutter_density: 0.01
  clutter_half_width_m: 15.0
  gate_gamma: 9.21
  name: pdaf_radar
  p0: 0.1
  p_detect: 0.95
  p_gate: 0.99
  period_s: 1.0
  q_factor: 1.0
  r_sd_m: 1.2
  track_window:
    enabled: true
    inlier_sigma: 2.5
    max_speed_mps: 10.0
    refine_passes: 3
    restart_margin: 8.0
    restart_support: 8
    scans: 12
  validation:
    accel_sd_mps2: 0.1
    base_seed: 20240601
    clutter_center: measurement
    clutter_density: 0.05
    clutter_half_width_m: 15.0
    gate_gamma: 9.21
    p0: 0.1
    p_detect: 0.95
    p_gate: 0.99
    q_factor: 10.0
    r_sd_m: 10.0
    runs: 200
    steps: 50
    truth_process_noise: true
    ts_s: 1.0
    x0:
    - 0.0
    - -50.0
    - 0.0
    - 2.0
limits:
  memory_gib: 8.0
plot:
  bands_time_s: null
  dpi: 120
  enabled: true
recover: null
scenario:
  case: null
  duration_s: 200.0
  file: null
  kind: sea
  name: ship_head_on
  own:
    heading_deg: 0.0
    speed_mps: 3.0
    waypoints:
    - x_m: 150.0
      y_m: 0.0
    x_m: -150.0
    y_m: 0.0
  random: null
  scale_m_per_nm: 25.0
  seed: 3
  speed_mps_per_kn: 0.25
  targets:
  - heading_deg: 180.0
    id: TS1
    speed_mps: 3.0
    x_m: 150.0
    y_m: 0.0
  title: Ship head-on (Rule 14)
seed: 0
solver:
  clearance_margin_m: 2.0
  codegen: O1
  cost_scale: 1.0e-05
  d_cpa_m: 15.0
  d_th_m: 15.0
  emergency:
    dt_s: 0.5
    enabled: true
    gain_m: 0.5
    goal_margin_m: 10.0
    heading_offsets_deg:
    - 0.0
    - 15.0
    - 30.0
    - 45.0
    - 60.0
    - 90.0
    - 120.0
    - 150.0
    - 180.0
    - -15.0
    - -30.0
    - -45.0
    - -60.0
    - -90.0
    - -120.0
    - -150.0
    horizon_s: 10.0
    k_d_nms_per_rad: 90000000.0
    k_p_nm_per_rad: 60000000.0
    overtaken_surge_fractions:
    - 1.0
    release_margin_m: 3.0
    surge_fractions:
    - 0.0
    - 0.32
    track_sigma_k: 1.0
    trigger_margin_m: 1.0
  goal_reached_m: 5.0
  horizon: 60
  ipopt_warm_start_push: 1.0e-06
  layer_starts_avoidance: true
  max_iter: 500
  mu_init: 0.0001
  name: nmpc_colregs
  nlp_solver: fatrop
  planner:
    _partial_: true
    _target_: stages.sea.components.ColregsPlanner
  q_psi: 100000.0
  q_r: 1.0
  q_u: 100000.0
  q_v: 1.0
  q_x: 100000.0
  q_y: 100000.0
  r_tau_r: 1.0e-08
  r_tau_u: 1.0e-08
  return_checks_course: true
  return_clear_range_m: 30.0
  return_requires_diverging: true
  safety_boundary_m: 5.0
  slack_weight: 1000000000.0
  stand_on_act_s: 20.0
  starboard_only_avoidance: true
  t_cpa_s: 20.0
  tangent_margin_m: 5.0
  tangent_reached_m: 8.0
  target_radius_m: 5.0
  tol: 1.0e-06
  ts_s: 0.1
surveillance: null
tcas: null
vehicle:
  d1_kgps: 21500.0
  d2_kgps: 97000.0
  d3_kgm2ps: 8020000.0
  m1_kg: 120000.0
  m2_kg: 172900.0
  m3_kgm2: 63600000.0
  name: usv_abdelaal
  radius_m: 5.0
  tau_r_max_nm: 10000000.0
  tau_u_max_n: 200000.0
  tau_u_min_n: 0.0
  v_coupling_sign: -1.0
