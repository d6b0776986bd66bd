# One Imazu encounter (Imazu 1987, Sawada et al. 2021 Table 4) from a CSV in the format of
# shared/oracle/maritime/imazu/imazu_cases_1_11.csv, scaled to the USV:
#   python run.py scenario=imazu scenario.file=PATH scenario.case=N
defaults:
  - schema_sea
  - _self_

name: imazu
kind: sea
title: "Imazu case"
duration_s: 200.0
seed: 3
file: ${oc.env:IMAZU_FILE,../shared/oracle/maritime/imazu/imazu_cases_1_11.csv}
case: 1
scale_m_per_nm: 25.0       # 6 NM -> 150 m, so the 15 m thresholds fit the geometry
speed_mps_per_kn: 0.25   # 12 kn -> 3 m/s; keeps every ship's arrival time at the origin equal
