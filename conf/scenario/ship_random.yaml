# @package _global_
# A seeded Imazu-style encounter (models/sea/encounters.py): 1-5 targets on collision courses with the own
# ship's path, aspects from every COLREGs sector, 0.5-1.5x own speed, holding course and speed.
#   python run.py scenario=ship_random scenario.seed=7 scenario.random.n_targets=3
defaults:
  - schema_sea@scenario
  - /kind: sea
  - _self_

scenario:
  name: ship_random
  title: "Seeded encounter"
  duration_s: 240.0
  seed: 0
  own: null
  targets: []
  random:
    n_targets: 1
    own_speed_mps: 3.0        # the Imazu 12 kn at 0.25 m/s per kn
    approach_m: 150.0         # 6 NM at 25 m per NM, as the Imazu cases
    beyond_m: 150.0
    speed_ratio_min: 0.5
    speed_ratio_max: 1.5
    spread_m: 30.0            # CPA points along the path within +-30 m (common or per target)
    miss_m: 5.0               # lateral miss at the CPA within +-5 m (inside the 15 m radius)
    min_start_separation_m: 40.0
