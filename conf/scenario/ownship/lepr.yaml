# A generic LEPR UAS (low-end performance representative) as the ownship of scenario=safety_uncor: its
# track drawn from MIT LL's LEPR statistics (encounter_models/lepr_uncor.txt, from
# em-pairing-uncor-importancesampling Example_Inputs/lepr_uncor_statistics.m and uncor_variables_lepr.m,
# X11), its performance the bounds of those variables: 40-100 KTAS, +-500 ft/min.  Manoeuvres at the
# bands' 3 deg/s and 0.25 g; R6's probTurn reads its 500 ft/min as a maximum vertical rate <= 1000 ft/min.
name: lepr
model: lepr_uncor
trajectories: null
sample_by_duration: false
altitude_layers_ft: null   # the model's own: 500-1200, 1200-3000, 3000-5000, 5000-18000 ft AGL
turn_rate_deg_s: null
vertical_accel_g: null
horizontal_accel_mps2: null
max_climb_fpm: 500.0       # uncor_variables_lepr.m bounds_initial, vertical rate
max_descent_fpm: 500.0
max_bank_deg: null         # track_limits' 30 deg: 6.3 deg/s at 100 kt
min_speed_kt: 40.0         # uncor_variables_lepr.m bounds_initial, airspeed
max_speed_kt: 100.0
