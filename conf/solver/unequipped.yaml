# @package _global_
# An ownship without DAA: the operator model's alerts are still computed and recorded (t_alert, the
# alerting outcomes), but the ownship never manoeuvres.  With scenario/intruder_equipage=tcas2 the
# ratios then measure the intruder's TCAS II alone against the same unequipped baseline.
defaults:
  - pilot_degas
  - _self_

solver:
  name: unequipped
  responds: false
