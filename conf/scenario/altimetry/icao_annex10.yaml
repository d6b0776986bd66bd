# P(NMAC) of each encounter under barometric altimetry error, as DEGAS's CommonMetrics.compute_pNMAC
# computes it ("post" error): 0 unless the HMD is inside the NMAC cylinder, else the chance that the
# true vertical miss is inside it given both altimeters' Laplace biases, ICAO Annex 10 Vol. IV 4.4.2.4
# (the table: models/air/surveillance/altimetry.py, ICAO_ANNEX10).
name: icao_annex10
own_transponder: mode_s       # assumption: a UAS ownship with a Mode S transponder (lambda_1)
intruder_transponder: mode_c  # assumption: a 1200-code intruder with Mode C (the table's mixture)
