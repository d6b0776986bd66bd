# A medium UAS as the ownship of scenario=safety_uncor (scenario/own_profile=uas_medium): straight and
# level at a constant airspeed.
name: uas_medium
speed_kt: 110.0
vs_fpm: 0.0
alt_ft: 4000.0   # AGL at the start
