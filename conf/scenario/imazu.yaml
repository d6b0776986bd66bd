# @package _global_
# One Imazu encounter (Imazu 1987, Sawada et al. 2021 Table 4) from a CSV in the format of
# shared/oracle/maritime/imazu/imazu_cases_1_11.csv, scaled to the USV:
#   python run.py scenario=imazu scenario.file=PATH scenario.case=N
defaults:
  - schema_sea@scenario
  - /kind: sea
  - _self_

scenario:
  name: imazu
  title: "Imazu case"
  duration_s: 200.0
  seed: 3
  file: ../shared/oracle/maritime/imazu/imazu_cases_1_11.csv   # relative to the working directory
  case: 1
