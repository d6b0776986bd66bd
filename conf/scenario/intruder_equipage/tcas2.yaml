# An intruder with TCAS II (scenario/intruder_equipage=tcas2): its TA/RA logic and the standard pilot
# response of tcas/v71 (5 s, 0.25 g; 2.5 s, 0.35 g for a strengthening or reversal), flown against the
# ownship's DAA in the mitigated flight (models.air.tcas.intruder_response; the operator model's flights).
defaults:
  - /tcas@tcas: v71
  - _self_

name: tcas2
tcas:                 # the air kind's fields an intruder's TCAS does not read (set, they are refused)
  lookahead_s: null   # it runs at every step of the encounter
  ra:
    table3_climb_max_fpm: null     # the thesis's Table 3
    table3_maintain_max_fpm: null
