# An intruder with TCAS II (scenario/intruder_equipage=tcas2): its TA/RA logic and the standard pilot
# response of tcas/v71 (5 s, 0.25 g; 2.5 s, 0.35 g for a strengthening or reversal), flown against the
# ownship's DAA in the mitigated flight (models.air.tcas.intruder_response; the operator model's flights).
defaults:
  - /tcas@tcas: v71
  - _self_

name: tcas2
