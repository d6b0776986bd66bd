# The ownship of scenario=safety_uncor flying as its DAA's bands assume (scenario/ownship=manned, the
# default): turns at the bands' 3 deg/s at most, vertical-speed changes at their 0.25 g, speed changes
# at their 2 m/s^2 (conf/bands/do365a.yaml), climb and descent within track_limits.  R6 flies the same
# rates (desiredTurnRate_dps = 3).  Set a field to fly the ownship apart from its bands.
name: manned
turn_rate_deg_s: null
vertical_accel_g: null
horizontal_accel_mps2: null
max_climb_fpm: null
max_descent_fpm: null
