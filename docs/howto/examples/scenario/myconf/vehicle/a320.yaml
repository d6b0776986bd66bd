# myconf/vehicle/a320.yaml   (python run.py --config-dir myconf vehicle=a320)
# An Airbus A320 from OpenAP: every field is given; null takes OpenAP's value.
defaults:
  - schema_aircraft
  - _self_

name: a320
openap_type: a320
max_bank_deg: 25.0
max_accel_mps2: 0.5
v_min_kt: null
v_max_kt: null
max_climb_fpm: null
max_descent_fpm: null
ceiling_ft: null
