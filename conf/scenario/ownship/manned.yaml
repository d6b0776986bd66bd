# The ownship of scenario=safety_uncor flying as its DAA's bands assume (scenario/ownship=manned, the
# default): its track drawn from the intruders' model (a manned aircraft), turns at the bands' 3 deg/s
# at most, vertical-speed changes at their 0.25 g, speed changes at their 2 m/s^2
# (conf/bands/do365a.yaml), climb, descent, bank and speed within track_limits.  R6 flies the same
# rates (desiredTurnRate_dps = 3).  Set a field to fly the ownship apart from its bands.
name: manned
model: null
trajectories: null
sample_by_duration: false
altitude_layers_ft: null
turn_rate_deg_s: null
vertical_accel_g: null
horizontal_accel_mps2: null
max_climb_fpm: null
max_descent_fpm: null
max_bank_deg: null
min_speed_kt: null
max_speed_kt: null
