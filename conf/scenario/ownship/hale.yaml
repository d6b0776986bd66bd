# A generic HALE UAS (high altitude, long endurance) as the ownship of scenario=safety_uncor: its track drawn
# from MIT LL's hale statistics (encounter_models/hale_uncor.txt, from em-pairing-uncor-importancesampling
# Example_Inputs/hale_uncor_statistics.m and uncor_variables.m, X11), its performance the bounds of
# those variables: 50-250 KTAS, -2500 to +4500 ft/min.  Manoeuvres at the bands' 3 deg/s and 0.25 g.
name: hale
model: hale_uncor
trajectories: null
sample_by_duration: false
altitude_layers_ft: null   # the model's own: 500-1200, 1200-3000, 3000-5000, 5000-18000 ft AGL
turn_rate_deg_s: null
vertical_accel_g: null
horizontal_accel_mps2: null
max_climb_fpm: 4500.0      # uncor_variables.m bounds_initial, vertical rate
max_descent_fpm: 2500.0
max_bank_deg: 35.0         # assumption: enough bank for the bands' 3 deg/s at 250 kt (34.5 deg); MIT gives none
min_speed_kt: 50.0         # uncor_variables.m bounds_initial, airspeed
max_speed_kt: 250.0
