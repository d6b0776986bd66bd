# A small fixed-wing UAS as the ownship of scenario=safety_uncor (scenario/own_profile=uas_small):
# straight and level at a constant airspeed, instead of a track sampled from the encounter model.
name: uas_small
speed_kt: 60.0
vs_fpm: 0.0
alt_ft: 2000.0   # AGL at the start (the scope less the largest VMD begins at 1500 ft)
